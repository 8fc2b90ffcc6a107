// Images of a recorded run: a perspective view beside orthographic top and side views, and
// single video frames with the time and phase on screen.
#pragma once

#include "backend.h"
#include "run_record.h"
#include "scene_builder.h"

namespace snookie::render {

struct ImageOptions {
  int width = 1600, height = 900;  // [px]
  int samples = 4;
  SceneOptions scene;
  double azimuth_deg = -130, elevation_deg = 31;  // of the perspective view (perspective_camera)
};

// Perspective (left two thirds), top and side (right, stacked), at the end of the run.
Image render_views(Backend& backend, const RunRecord& run, const ImageOptions& options = {});

// Time, phase and speed at sample `index`, drawn in the top-left corner.
void draw_hud(Image& image, const RunRecord& run, size_t index);
// A caption with a dark background at (x, y) (top-left corner of the box).
void draw_caption(Image& image, const std::string& text, int x, int y, int pixel_height = 16);

}  // namespace snookie::render
