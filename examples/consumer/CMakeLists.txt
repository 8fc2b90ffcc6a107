# A project of its own that uses an installed snookie: its tests assert collision outcomes.
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<snookie prefix>
#   cmake --build build/consumer && ctest --test-dir build/consumer
cmake_minimum_required(VERSION 3.25)
project(snookie_consumer LANGUAGES CXX)

# The public headers need no more than C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(snookie 0.1 REQUIRED)
find_package(GTest REQUIRED)

enable_testing()
add_executable(collision_test collision_test.cc)
target_link_libraries(collision_test PRIVATE snookie::snookie GTest::gtest_main)
target_compile_options(collision_test PRIVATE -Wall -Wextra -Wpedantic)
# The example worlds the package installs (share/snookie/worlds).
target_compile_definitions(collision_test PRIVATE WORLDS_DIR="${SNOOKIE_WORLDS_DIR}")

include(GoogleTest)
gtest_discover_tests(collision_test)
