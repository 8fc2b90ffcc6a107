# `cmake --install`: the public headers, the libraries, the `snookie` tool and the mesh importer,
# the example worlds and assets, a CMake package (find_package(snookie) gives snookie::snookie)
# and snookie.pc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SNOOKIE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/snookie")
set(SNOOKIE_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/snookie")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/snookie" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS snookie_lib EXPORT snookieTargets
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(TARGETS snookie RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# Started by the library to read mesh files (src/mesh/import_child.h); found from a program in
# bin/ at ../libexec/snookie, or at the configured prefix's.
install(TARGETS snookie_mesh_import RUNTIME DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/snookie")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/worlds/" DESTINATION "${SNOOKIE_INSTALL_DATADIR}/worlds")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/assets/" DESTINATION "${SNOOKIE_INSTALL_DATADIR}/assets"
        PATTERN ".gitkeep" EXCLUDE)

install(EXPORT snookieTargets NAMESPACE snookie:: DESTINATION "${SNOOKIE_INSTALL_CMAKEDIR}")

# A shared libsnookie keeps its dependencies to itself; a static one hands them to its
# consumers, and then the package finds them again (and snookie.pc requires them).
if(SNOOKIE_SHARED)
  set(SNOOKIE_PC_REQUIRES "")
else()
  set(SNOOKIE_PC_REQUIRES "bullet-float64 yaml-cpp fmt assimp nettle sqlite3")
endif()

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/snookieConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/snookieConfig.cmake"
  INSTALL_DESTINATION "${SNOOKIE_INSTALL_CMAKEDIR}"
  PATH_VARS SNOOKIE_INSTALL_DATADIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/snookieConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/snookieConfig.cmake"
              "${PROJECT_BINARY_DIR}/snookieConfigVersion.cmake"
        DESTINATION "${SNOOKIE_INSTALL_CMAKEDIR}")

# snookie.pc finds the prefix from its own folder, so that `cmake --install --prefix` works.
file(RELATIVE_PATH SNOOKIE_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
string(REGEX REPLACE "/$" "" SNOOKIE_PC_TO_PREFIX "${SNOOKIE_PC_TO_PREFIX}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/snookie.pc.in" "${PROJECT_BINARY_DIR}/snookie.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/snookie.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
