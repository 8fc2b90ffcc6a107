// A plain line plot of several series against a shared x axis (snookie flow compare --plots).
// CPU-drawn: it needs no GL backend.
#pragma once

#include <string>
#include <vector>

#include "image.h"

namespace snookie::render {

struct LineSeries {
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;  // drawn as markers only, no line
};

// One colour per series (series_color order); a horizontal reference line at `reference` when
// it is finite.
Image line_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                const std::vector<LineSeries>& series, double reference, int width = 1100,
                int height = 700);

}  // namespace snookie::render
