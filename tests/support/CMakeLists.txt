# snookie_testing: what tests, benchmarks, fuzz targets and tools/make-assets share and the
# library does not need: meshes of simple shapes, mesh writers, the brute-force mesh query,
# a forked importer for testing the import protocol, and an SVD for the mixer's tests.
add_library(snookie_testing STATIC
  fork_import.cc
  mesh_reference.cc
  mesh_writer.cc
  shapes.cc
  svd.cc
)
target_include_directories(snookie_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snookie_testing PUBLIC snookie_lib)
