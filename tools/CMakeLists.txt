add_executable(snookie
  snookie/main.cc
  snookie/command_support.cc
  snookie/info_command.cc
  snookie/run_command.cc
  snookie/sensor_command.cc
  snookie/figure_command.cc
)
target_link_libraries(snookie PRIVATE snookie_core CLI11::CLI11 spdlog::spdlog)
# Where `snookie figure fig9` finds its default world.
target_compile_definitions(snookie PRIVATE SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

if(SNOOKIE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(snookie_bench bench/step_bench.cc)
  target_link_libraries(snookie_bench PRIVATE snookie_core benchmark::benchmark)
  target_compile_definitions(snookie_bench PRIVATE
    SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
endif()
