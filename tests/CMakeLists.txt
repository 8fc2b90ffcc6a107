# One test binary; each file mirrors a source file under src/ (tests/hydro/drag_test.cc tests
# src/hydro/drag.cc). CTest discovers every TEST.
include(GoogleTest)
add_executable(snookie_tests
  api/controller_test.cc
  api/error_test.cc
  api/flow_test.cc
  api/sensor_test.cc
  api/simulation_test.cc
  api/world_test.cc
  batch/batch_run_test.cc
  batch/generators_test.cc
  batch/report_test.cc
  batch/sampling_test.cc
  batch/statistics_test.cc
  control/allocation_test.cc
  control/autopilot_test.cc
  control/imu_test.cc
  control/mixer_test.cc
  control/open_loop_test.cc
  control/pd_test.cc
  control/wall_avoidance_test.cc
  flow/dipole_test.cc
  flow/exact_flow_test.cc
  flow/legendre_test.cc
  flow/mirror_images_test.cc
  flow/panel_method_test.cc
  flow/source_panel_test.cc
  flow/sphere_wall_table_test.cc
  flow/sphere_wall_test.cc
  geometry/nearest_surface_test.cc
  geometry/obstacle_index_test.cc
  geometry/shape_check_test.cc
  hydro/added_mass_test.cc
  hydro/capsule_test.cc
  hydro/drag_test.cc
  hydro/hull_motion_test.cc
  hydro/kirchhoff_test.cc
  hydro/restoring_test.cc
  io/output_dir_test.cc
  io/run_files_test.cc
  math/rotation_test.cc
  mesh/import_child_test.cc
  mesh/mesh_loader_test.cc
  mesh/mesh_query_test.cc
  mesh/ray_winding_test.cc
  mesh/segment_distance_test.cc
  mesh/triangle_mesh_test.cc
  model/hull_clearance_test.cc
  model/vehicle_test.cc
  physics/bullet_world_test.cc
  sensors/thermistor_bank_test.cc
  sensors/thermistor_test.cc
  sim/autopilot_loop_test.cc
  sim/collision_test.cc
  sim/clearance_test.cc
  sim/control_test.cc
  sim/divergence_test.cc
  sim/goal_test.cc
  sim/drag_rig_test.cc
  sim/free_motion_test.cc
  sim/imu_test.cc
  sim/self_motion_test.cc
  sim/sensor_flow_test.cc
  sim/step_test.cc
  sim/wall_direction_test.cc
  tools/cli_test.cc
  world/field_spec_test.cc
  world/malformed_test.cc
  world/overrides_test.cc
  world/world_file_test.cc
  world/world_writer_test.cc
  support/shapes_test.cc
)
target_link_libraries(snookie_tests PRIVATE snookie_testing GTest::gtest_main)
# Nearly every test parses GoogleTest and Eigen; parsing them once saves minutes of CI.
target_precompile_headers(snookie_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <Eigen/Geometry>)
if(SNOOKIE_BUILD_RENDER)
  target_sources(snookie_tests PRIVATE
    render/camera_test.cc
    render/dashboard_test.cc
    render/osmesa_backend_test.cc
    render/plot_test.cc
    render/scene_test.cc
    render/video_test.cc
  )
  target_link_libraries(snookie_tests PRIVATE snookie_render)
  target_compile_definitions(snookie_tests PRIVATE SNOOKIE_HAVE_RENDER
                             $<$<BOOL:${SNOOKIE_OSMESA}>:SNOOKIE_HAVE_OSMESA>)
endif()
target_compile_definitions(snookie_tests PRIVATE
  SNOOKIE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds"
  SNOOKIE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SNOOKIE_CLI="$<TARGET_FILE:snookie>"
  SNOOKIE_VERSION_STRING="${PROJECT_VERSION}")
add_dependencies(snookie_tests snookie snookie_mesh_import)
gtest_discover_tests(snookie_tests DISCOVERY_TIMEOUT 60)

# The layer check (tools/check-layers.py) on the tree, and on a copy with planted violations.
add_test(NAME CheckLayers.TheTreeKeepsItsLayers
         COMMAND python3 "${PROJECT_SOURCE_DIR}/tools/check-layers.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME CheckLayers.FailsOnEachPlantedInclude
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers_test.sh")

# The Python module (pytest, one test per file), against the module in the build tree.
if(SNOOKIE_HAVE_PYTHON)
  file(GLOB _python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(file IN LISTS _python_tests)
    get_filename_component(name "${file}" NAME_WE)
    add_test(NAME Python.${name}
             COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${file}")
    set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SNOOKIE_WORLDS_DIR=${PROJECT_SOURCE_DIR}/worlds;SNOOKIE_TEST_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data;SNOOKIE_CLI=$<TARGET_FILE:snookie>")
  endforeach()
endif()

# Batches over MPI ranks and shards: the rows of one job, of two ranks and of two merged shards
# are the same.
if(SNOOKIE_HAVE_MPI AND SNOOKIE_MPIRUN)
  add_test(NAME BatchMpi.RanksAndShardsGiveTheRowsOfOneJob
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tools/batch_mpi_test.sh"
                   "$<TARGET_FILE:snookie>" "${SNOOKIE_MPIRUN}" "${PROJECT_SOURCE_DIR}/worlds")
endif()
