# One test binary; each file mirrors a source file under src/ (tests/hydro/drag_test.cc tests
# src/hydro/drag.cc). CTest discovers every TEST.
include(GoogleTest)
add_executable(snookie_tests
  hydro/added_mass_test.cc
)
target_link_libraries(snookie_tests PRIVATE snookie_core GTest::gtest_main)
target_compile_definitions(snookie_tests PRIVATE
  SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds"
  SNOOKIE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SNOOKIE_CLI="$<TARGET_FILE:snookie>")
add_dependencies(snookie_tests snookie)
gtest_discover_tests(snookie_tests DISCOVERY_TIMEOUT 60)
