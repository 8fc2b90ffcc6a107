# libFuzzer targets (clang only; SNOOKIE_BUILD_FUZZ=ON). Run them with tools/fuzz.sh.
foreach(target world_fuzz mesh_fuzz)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE snookie_testing)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  add_dependencies(${target} snookie_mesh_import)  # a world's meshes are read by it
endforeach()
