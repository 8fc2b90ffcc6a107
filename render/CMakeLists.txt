# Offscreen rendering: a GL-free scene, 2-D plots, images and videos. Only osmesa_backend.cc
# includes GL; with SNOOKIE_OSMESA=OFF a no-op backend takes its place and 3-D views report
# that they are unavailable.
option(SNOOKIE_OSMESA "Render 3-D views with OSMesa (else a no-op backend)" ON)

find_package(PNG REQUIRED)
find_path(STB_INCLUDE_DIR stb_truetype.h PATH_SUFFIXES stb REQUIRED)
set(SNOOKIE_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for labels (fonts-dejavu-core)")

add_library(snookie_render STATIC
  batch_plots.cc
  camera.cc
  canvas.cc
  dashboard.cc
  font.cc
  image.cc
  line_plot.cc
  plot.cc
  run_record.cc
  scene.cc
  scene_builder.cc
  video.cc
  views.cc
)
target_include_directories(snookie_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(snookie_render SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(snookie_render PRIVATE SNOOKIE_FONT_FILE="${SNOOKIE_FONT_FILE}")
target_link_libraries(snookie_render PUBLIC snookie_lib PRIVATE PNG::PNG)
# Linked into the Python extension too, a shared object.
set_target_properties(snookie_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(SNOOKIE_OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  target_sources(snookie_render PRIVATE osmesa_backend.cc)
  # libOSMesa exports every GL entry point; linking libGL as well breaks it.
  target_link_libraries(snookie_render PRIVATE PkgConfig::OSMESA)
else()
  target_sources(snookie_render PRIVATE null_backend.cc)
endif()
