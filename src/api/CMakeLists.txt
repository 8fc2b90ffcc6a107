# The public C++ API (include/snookie/), a thin layer over snookie_core. Installed and exported
# as snookie::snookie (cmake/SnookieInstall.cmake).
include(GNUInstallDirs)

# A World built in code gets Snookie's vehicle file compiled in.
set(SNOOKIE_DEFAULT_VEHICLE "${PROJECT_SOURCE_DIR}/worlds/vehicles/snookie.yaml")
file(READ "${SNOOKIE_DEFAULT_VEHICLE}" SNOOKIE_DEFAULT_VEHICLE_YAML)
configure_file(default_vehicle.cc.in "${CMAKE_CURRENT_BINARY_DIR}/default_vehicle.cc" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${SNOOKIE_DEFAULT_VEHICLE}")

add_library(snookie_api STATIC
  controller.cc
  sensor.cc
  simulation.cc
  world.cc
  "${CMAKE_CURRENT_BINARY_DIR}/default_vehicle.cc"
)
add_library(snookie::snookie ALIAS snookie_api)
target_include_directories(snookie_api PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers need C++17 only; the library itself is built as C++20.
target_compile_features(snookie_api PUBLIC cxx_std_17)
target_link_libraries(snookie_api PRIVATE snookie_core $<BUILD_INTERFACE:snookie_flags>)
# Loading a mesh starts snookie-mesh-import (src/CMakeLists.txt).
add_dependencies(snookie_api snookie_mesh_import)
set_target_properties(snookie_api PROPERTIES OUTPUT_NAME snookie EXPORT_NAME snookie)
