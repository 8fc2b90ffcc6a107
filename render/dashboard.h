// 2-D plots of a run: the paper's Fig.-4 dashboard (the path in three coordinate planes and
// time plots of attitude, depth, speed and sensor voltages), the Fig.-9 path plot, and time
// traces for the drag-rig figures. CPU-drawn: they need no GL backend.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plot.h"
#include "run_record.h"

namespace snookie::render {

// Shades the section of every obstacle by the plane through `through` spanned by world axes
// `h` and `v` (0 x, 1 y, 2 z): each pixel of the plot asks the nearest-surface query whether
// it is inside, so every obstacle shape is drawn the same way.
void shade_obstacle_sections(Canvas& canvas, const Plot& plot, const model::Model& model, int h,
                             int v, const math::Vec3& through);

struct DashboardOptions {
  int width = 1600, height = 1000;  // [px]
};

// The dashboard with data up to time t_until (the whole run when infinite); axis ranges are
// those of the whole run, so video frames do not jump.
Image dashboard(const RunRecord& run, double t_until, const DashboardOptions& options = {});

// Frames of the dashboard: the axes and obstacle sections are drawn once, and the series,
// their layout and the path's coordinates and colours are computed once.
class DashboardAnimator {
 public:
  DashboardAnimator(const RunRecord& run, const DashboardOptions& options);
  ~DashboardAnimator();
  Image frame(double t_until) const;

 private:
  struct Parts;
  const RunRecord& run_;
  DashboardOptions options_;
  Image background_;
  std::unique_ptr<const Parts> parts_;
};

// Fig. 9: the top view of the path coloured by phase, the obstacles' sections at the start
// depth, markers at detection, stop and contact, and the estimated and true wall directions.
Image path_plot(const RunRecord& run, int width = 1200, int height = 900);

struct Trace {
  std::string label;
  const std::vector<double>* values;
  Rgba color;
};
// Time traces with a vertical marker at t = 0 (the closest approach of the drag-rig figures).
Image trace_plot(const std::string& title, const std::string& y_label, const std::vector<double>& t,
                 const std::vector<Trace>& traces, const std::string& marker_label,
                 int width = 1200, int height = 700);

// A palette of distinguishable line colours.
Rgba series_color(size_t i);

}  // namespace snookie::render
