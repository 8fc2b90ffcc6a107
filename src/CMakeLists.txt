# The simulator library. Third-party walls: Bullet only in physics/, yaml-cpp only in world/,
# assimp only in mesh/mesh_loader.cc.
add_library(snookie_core STATIC
  control/allocation.cc
  control/autopilot.cc
  control/imu.cc
  control/mixer.cc
  control/open_loop.cc
  control/pd.cc
  control/wall_avoidance.cc
  flow/dipole.cc
  flow/mirror_images.cc
  hydro/added_mass.cc
  hydro/capsule.cc
  hydro/drag.cc
  hydro/kirchhoff.cc
  hydro/restoring.cc
  io/output_dir.cc
  io/run_files.cc
  mesh/binary_stl.cc
  mesh/fd_io.cc
  mesh/huge_pages.cc
  mesh/import_child.cc
  mesh/mesh_loader.cc
  mesh/mesh_query.cc
  mesh/segment_distance.cc
  mesh/mesh_writer.cc
  mesh/shapes.cc
  mesh/triangle_mesh.cc
  model/model.cc
  model/vehicle.cc
  physics/bullet_world.cc
  sensors/thermistor.cc
  sensors/thermistor_bank.cc
  sim/controller.cc
  sim/data.cc
  sim/divergence.cc
  sim/drag_rig.cc
  sim/dynamics.cc
  sim/integrate.cc
  sim/lateral_line.cc
  sim/record.cc
  sim/step.cc
  world/input_error.cc
  world/nearest_surface.cc
  world/obstacles.cc
  world/overrides.cc
  world/start_clearance.cc
  world/vehicle_file.cc
  world/world_file.cc
  world/world_writer.cc
  world/yaml_reader.cc
)
# Nearly every source parses Eigen (math/rotation.h); parsing it once saves minutes of CI.
target_precompile_headers(snookie_core PRIVATE <Eigen/Dense> <Eigen/Geometry>)
# Installed only as the implementation of snookie::snookie: its headers and flags stay in the tree.
target_include_directories(snookie_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(snookie_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt $<BUILD_INTERFACE:snookie_flags>
  PRIVATE PkgConfig::BULLET yaml-cpp assimp::assimp Threads::Threads)
