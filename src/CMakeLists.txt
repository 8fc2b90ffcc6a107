# libsnookie: the simulator and its C++ API (include/snookie/) in one library, shared by default.
# Third-party walls (docs/architecture.md, checked by tools/check-layers.py): Bullet only in
# physics/, yaml-cpp only in world/, assimp only in mesh/mesh_loader.cc. They, fmt and the rest
# are private: a consumer of the installed library needs nothing but snookie's own package.
include(GNUInstallDirs)

# A World built in code gets Snookie's vehicle file compiled in.
set(SNOOKIE_DEFAULT_VEHICLE "${PROJECT_SOURCE_DIR}/worlds/vehicles/snookie.yaml")
file(READ "${SNOOKIE_DEFAULT_VEHICLE}" SNOOKIE_DEFAULT_VEHICLE_YAML)
configure_file(api/default_vehicle.cc.in "${CMAKE_CURRENT_BINARY_DIR}/default_vehicle.cc" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${SNOOKIE_DEFAULT_VEHICLE}")

if(SNOOKIE_SHARED)
  set(_snookie_kind SHARED)
else()
  set(_snookie_kind STATIC)
endif()
add_library(snookie_lib ${_snookie_kind}
  api/controller.cc
  api/flow.cc
  api/sensor.cc
  api/simulation.cc
  api/world.cc
  base/error.cc
  base/outcome.cc
  base/types.cc
  base/version.cc
  batch/batch_run.cc
  batch/generators.cc
  batch/report.cc
  batch/results_store.cc
  batch/sampling.cc
  batch/statistics.cc
  control/allocation.cc
  control/autopilot.cc
  control/imu.cc
  control/mixer.cc
  control/open_loop.cc
  control/pd.cc
  control/wall_avoidance.cc
  flow/dipole.cc
  flow/exact_flow.cc
  flow/legendre.cc
  flow/mirror_images.cc
  flow/panel_method.cc
  flow/source_panel.cc
  flow/sphere_wall.cc
  flow/sphere_wall_table.cc
  geometry/nearest_surface.cc
  geometry/obstacle_index.cc
  geometry/obstacles.cc
  geometry/shape_check.cc
  hydro/added_mass.cc
  hydro/capsule.cc
  hydro/drag.cc
  hydro/hull_motion.cc
  hydro/kirchhoff.cc
  hydro/restoring.cc
  io/digest.cc
  io/output_dir.cc
  io/run_files.cc
  mesh/binary_stl.cc
  mesh/fd_io.cc
  mesh/huge_pages.cc
  mesh/import_child.cc
  mesh/mesh_loader.cc
  mesh/mesh_query.cc
  mesh/ray_winding.cc
  mesh/segment_distance.cc
  mesh/triangle_mesh.cc
  model/hull_clearance.cc
  model/model.cc
  model/vehicle.cc
  physics/bullet_world.cc
  sensors/thermistor.cc
  sensors/thermistor_bank.cc
  sim/clearance.cc
  sim/control.cc
  sim/data.cc
  sim/divergence.cc
  sim/goal.cc
  sim/drag_rig.cc
  sim/imu.cc
  sim/integrate.cc
  sim/nearby_obstacles.cc
  sim/record.cc
  sim/self_motion.cc
  sim/sensor_flow.cc
  sim/sensors.cc
  sim/step.cc
  sim/wall_direction.cc
  sim/wrench.cc
  world/field_spec.cc
  world/overrides.cc
  world/vehicle_file.cc
  world/world_file.cc
  world/world_writer.cc
  world/yaml_reader.cc
  "${CMAKE_CURRENT_BINARY_DIR}/default_vehicle.cc"
)
add_library(snookie::snookie ALIAS snookie_lib)
set_target_properties(snookie_lib PROPERTIES OUTPUT_NAME snookie EXPORT_NAME snookie
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Nearly every source parses Eigen (math/rotation.h); parsing it once saves minutes of CI.
target_precompile_headers(snookie_lib PRIVATE <Eigen/Dense> <Eigen/Geometry>)
# Installed: the public headers alone (C++17). In the build tree the internal headers are
# visible too, for the tool, the renderer, the tests and the benchmarks.
target_include_directories(snookie_lib PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_features(snookie_lib PUBLIC cxx_std_17)
target_link_libraries(snookie_lib
  PUBLIC $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
         $<BUILD_INTERFACE:fmt::fmt> $<BUILD_INTERFACE:snookie_flags>
  PRIVATE PkgConfig::BULLET yaml-cpp assimp::assimp fmt::fmt Threads::Threads)
# The version and git revision (snookie --version, summary.json), looked up at every build.
add_custom_target(snookie_revision
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${PROJECT_BINARY_DIR}/generated/snookie_revision.h -DVERSION=${PROJECT_VERSION}
          -P "${PROJECT_SOURCE_DIR}/cmake/revision.cmake"
  BYPRODUCTS "${PROJECT_BINARY_DIR}/generated/snookie_revision.h"
  COMMENT "Source revision")
add_dependencies(snookie_lib snookie_revision)
target_include_directories(snookie_lib PRIVATE "${PROJECT_BINARY_DIR}/generated")
# Batch results (batch/results_store.cc).
find_package(SQLite3 REQUIRED)
target_link_libraries(snookie_lib PRIVATE SQLite::SQLite3)
# SHA-256 of the resolved world in summary.json (io/digest.cc).
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(snookie_lib PRIVATE PkgConfig::NETTLE)

# The program load_mesh starts to run assimp in a fresh process (mesh/import_child.h), and
# where the library looks for it besides beside the running program: in this build's tree and
# in the install prefix.
include(GNUInstallDirs)
add_executable(snookie_mesh_import mesh/import_main.cc)
set_target_properties(snookie_mesh_import PROPERTIES OUTPUT_NAME snookie-mesh-import
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/libexec/snookie")
target_link_libraries(snookie_mesh_import PRIVATE snookie_lib)
# Installed in libexec/snookie: the library is two folders up, in lib.
file(RELATIVE_PATH _importer_to_lib "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBEXECDIR}/snookie"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(snookie_mesh_import PROPERTIES INSTALL_RPATH "$ORIGIN/${_importer_to_lib}")
# Programs that load meshes start it, so they depend on it (add_dependencies in their folders).
file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/generated/mesh/importer_paths.h" CONTENT
"// Generated by src/CMakeLists.txt: where this build's snookie-mesh-import is.
#pragma once
namespace snookie::mesh {
inline constexpr const char* kMeshImporterBuilt = \"$<TARGET_FILE:snookie_mesh_import>\";
inline constexpr const char* kMeshImporterInstalled = \"${CMAKE_INSTALL_FULL_LIBEXECDIR}/snookie/snookie-mesh-import\";
}  // namespace snookie::mesh
")
