// Plots of a batch (snookie batch report --plots): a success rate against a swept value with
// its Wilson interval, one line per group of the other values; and the first contacts of the
// failed runs over the field, seen from above. CPU-drawn: they need no GL backend.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "image.h"

namespace snookie::render {

struct RateSeries {
  std::string label;
  std::vector<double> x, rate, low, high;  // per point: the value, the rate and its interval
};

Image rate_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                const std::vector<RateSeries>& series, int width = 1100, int height = 700);

struct MapPoint {
  double x = 0, y = 0;  // world frame [m]
};

// The contact points (red) and the start (grey) in the horizontal plane, one metre as long on
// both axes.
Image failure_map(const std::string& title, const std::vector<MapPoint>& contacts,
                  const std::optional<MapPoint>& start, int width = 1000, int height = 900);

}  // namespace snookie::render
