// The scene of a recorded run at one instant: obstacles, a floor grid, the hull with its nose
// and thruster gondolas, the sensors coloured by their filtered voltage, the path so far
// coloured by controller phase or by speed, markers at detection, stop and contact, and arrows
// for the estimated and the true wall direction at each detection.
#pragma once

#include "camera.h"
#include "run_record.h"
#include "scene.h"

namespace snookie::render {

enum class PathColoring { kPhase, kSpeed };

struct SceneOptions {
  PathColoring coloring = PathColoring::kPhase;
  double sensor_scale = 1e-3;  // filtered voltage that saturates the sensor colours [V]
  bool show_hull = true;
};

// Everything worth framing: the whole path and the finite obstacles near it.
Bounds run_bounds(const RunRecord& run);
// What does not move: the floor grid and the obstacles, frozen (see freeze) so that the frames
// of a video and the views of an image, which copy it, share one upload.
Scene build_static_scene(const RunRecord& run);
// Adds what is seen at sample `index`: the path up to it, the hull and sensors, and markers of
// the events before it.
void add_moment(Scene& scene, const RunRecord& run, size_t index, const SceneOptions& options = {});
// Both of the above.
Scene build_scene(const RunRecord& run, size_t index, const SceneOptions& options = {});

// Colours shared with the 2-D plots.
Rgba phase_color(int phase);
Rgba speed_color(double fraction);      // 0 slow .. 1 fast
Rgba diverging_color(double fraction);  // -1 blue .. 0 white .. +1 red
const char* phase_label(int phase);

}  // namespace snookie::render
