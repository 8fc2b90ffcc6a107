add_executable(snookie
  snookie/main.cc
  snookie/command_support.cc
  snookie/info_command.cc
  snookie/run_command.cc
  snookie/sensor_command.cc
  snookie/figure_command.cc
  snookie/flow_command.cc
  snookie/batch_command.cc
  snookie/mpi_batch.cc
)
target_link_libraries(snookie PRIVATE snookie_lib CLI11::CLI11 spdlog::spdlog)
add_dependencies(snookie snookie_mesh_import)  # reads meshes with it
if(SNOOKIE_BUILD_RENDER)
  target_sources(snookie PRIVATE snookie/render_command.cc snookie/batch_plots_command.cc)
  target_link_libraries(snookie PRIVATE snookie_render)
  target_compile_definitions(snookie PRIVATE SNOOKIE_HAVE_RENDER)
endif()
# Batch runs over MPI ranks (the C API of OpenMPI, through its CXX component; mpi_batch.cc only).
if(SNOOKIE_HAVE_MPI)
  target_link_libraries(snookie PRIVATE MPI::MPI_CXX)
  target_compile_definitions(snookie PRIVATE SNOOKIE_HAVE_MPI)
endif()
# Where `snookie figure fig9` finds its default world.
target_compile_definitions(snookie PRIVATE SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

# Writes the meshes in assets/ (`make_assets assets` from the source folder).
add_executable(make_assets make-assets/make_assets.cc)
target_link_libraries(make_assets PRIVATE snookie_testing)
add_dependencies(make_assets snookie_mesh_import)  # it reads back what it wrote

if(SNOOKIE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(snookie_bench bench/step_bench.cc bench/batch_bench.cc bench/flow_bench.cc)
  target_link_libraries(snookie_bench PRIVATE snookie_lib benchmark::benchmark)
  target_compile_definitions(snookie_bench PRIVATE
    SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  if(SNOOKIE_BUILD_RENDER)
    add_executable(snookie_render_bench bench/render_bench.cc)
    target_link_libraries(snookie_render_bench PRIVATE snookie_render benchmark::benchmark)
    target_compile_definitions(snookie_render_bench PRIVATE
      SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  endif()
  add_executable(snookie_mesh_bench bench/mesh_bench.cc)
  target_link_libraries(snookie_mesh_bench PRIVATE snookie_testing benchmark::benchmark)
  # Both load meshes, which starts snookie-mesh-import.
  add_dependencies(snookie_bench snookie_mesh_import)
  add_dependencies(snookie_mesh_bench snookie_mesh_import)
endif()
