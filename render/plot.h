// 2-D line plots with axes, ticks and labels on a Canvas: the building block of the dashboard
// and of the figure plots.
#pragma once

#include <string>
#include <vector>

#include "canvas.h"

namespace snookie::render {

struct Range {
  double lo = 0, hi = 1;
};

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them, inside [lo, hi].
std::vector<double> nice_ticks(const Range& r, int target = 5);
// The smallest range of tick-aligned ends that holds every finite value (and `include` values);
// a flat or empty set gets a small range around it.
// The range spans at least `min_span` (centred on the data): a flat trace stays readable.
Range nice_range(const std::vector<double>& values, int target = 5, double min_span = 0);
Range nice_range(const std::vector<const std::vector<double>*>& values, int target = 5,
                 double min_span = 0);
// A tick label with as many decimals as the tick step needs.
std::string tick_label(double value, double step);

struct LegendEntry {
  std::string label;
  Rgba color;
};

class Plot {
 public:
  // `area` is the data rectangle in pixels; labels go outside it (leave margins).
  Plot(Canvas& canvas, const Rect& area, Range x, Range y);
  // The data rectangle of a panel after the usual margins for tick labels and titles.
  static Rect inner_area(const Rect& panel, int font_px = 13);
  // Widens one range so that one metre is as long on both axes.
  static void equal_aspect(const Rect& area, Range& x, Range& y);

  Vec2 to_pixel(double x, double y) const;
  const Rect& area() const { return area_; }
  const Range& x_range() const { return x_; }
  const Range& y_range() const { return y_; }

  // Background, grid at the ticks, frame, tick labels, axis labels and title.
  void axes(const std::string& title, const std::string& x_label, const std::string& y_label,
            int font_px = 13);
  void series(const std::vector<double>& x, const std::vector<double>& y, Rgba color,
              double width = 1.5);
  // One colour per segment (colors[i] for the segment from point i to i + 1).
  void series(const std::vector<double>& x, const std::vector<double>& y,
              const std::vector<Rgba>& colors, double width = 1.5);
  void vline(double x, Rgba color, const std::string& label = "", double width = 1.2);
  void hline(double y, Rgba color, double width = 1.2);
  void segment(double x0, double y0, double x1, double y1, Rgba color, double width = 2);
  void marker(double x, double y, Rgba color, double radius_px = 4);
  void legend(const std::vector<LegendEntry>& entries, int font_px = 12);

 private:
  Canvas& canvas_;
  Rect area_;
  Range x_, y_;
};

}  // namespace snookie::render
