# The Python module `snookie` (docs/python.md): the package in python/snookie with the pybind11
# extension snookie._snookie, laid out in the build tree as it is installed, so that
# PYTHONPATH=build/<preset>/python imports it; `cmake --install` puts it into the prefix's
# lib/python3.X/dist-packages (on Debian's sys.path for /usr/local).
set(_package "${CMAKE_CURRENT_BINARY_DIR}/snookie")
# NO_EXTRAS: no link-time optimisation (minutes of CI for nothing the bindings need).
pybind11_add_module(snookie_python MODULE NO_EXTRAS src/module.cc src/avoidance_task.cc)
set_target_properties(snookie_python PROPERTIES OUTPUT_NAME _snookie
                      LIBRARY_OUTPUT_DIRECTORY "${_package}")
target_link_libraries(snookie_python PRIVATE snookie_lib)
if(SNOOKIE_BUILD_RENDER)
  target_link_libraries(snookie_python PRIVATE snookie_render)
  target_compile_definitions(snookie_python PRIVATE SNOOKIE_HAVE_RENDER)
endif()

set(_sources __init__.py env.py _snookie.pyi py.typed)
foreach(f IN LISTS _sources)
  configure_file(snookie/${f} "${_package}/${f}" COPYONLY)
endforeach()

set(SNOOKIE_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
# The installed extension finds libsnookie in the prefix's library folder.
file(RELATIVE_PATH _module_to_lib "${CMAKE_INSTALL_PREFIX}/${SNOOKIE_PYTHON_INSTALL_DIR}/snookie"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(snookie_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_module_to_lib}")
install(TARGETS snookie_python LIBRARY DESTINATION "${SNOOKIE_PYTHON_INSTALL_DIR}/snookie")
list(TRANSFORM _sources PREPEND snookie/)
install(FILES ${_sources} DESTINATION "${SNOOKIE_PYTHON_INSTALL_DIR}/snookie")
