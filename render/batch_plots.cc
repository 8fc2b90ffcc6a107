#include "batch_plots.h"

#include <algorithm>

#include "dashboard.h"
#include "plot.h"

namespace snookie::render {

Image rate_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                const std::vector<RateSeries>& series, int width, int height) {
  Image img(width, height, {246, 247, 249, 255});
  Canvas c(img);
  std::vector<double> xs;
  for (const RateSeries& s : series) xs.insert(xs.end(), s.x.begin(), s.x.end());
  Range xr = nice_range(xs);
  const double pad = 0.04 * (xr.hi - xr.lo);
  xr = {xr.lo - pad, xr.hi + pad};
  const int font = std::clamp(height / 50, 11, 18);
  const Rect area =
      Plot::inner_area({0, 0, static_cast<double>(width), static_cast<double>(height)}, font);
  Plot plot(c, area, xr, {0, 1.05});
  plot.axes(title, x_label, y_label, font);
  // Series side by side: each nudged by a fraction of the span, so intervals do not hide.
  const double nudge = series.size() > 1 ? 0.008 * (xr.hi - xr.lo) : 0;
  std::vector<LegendEntry> legend;
  for (size_t k = 0; k < series.size(); ++k) {
    const RateSeries& s = series[k];
    const Rgba color = series_color(k);
    const double dx = nudge * (static_cast<double>(k) - 0.5 * (series.size() - 1.0));
    std::vector<double> x;
    for (double v : s.x) x.push_back(v + dx);
    plot.series(x, s.rate, color, 2);
    for (size_t i = 0; i < x.size(); ++i) {
      plot.segment(x[i], s.low[i], x[i], s.high[i], color, 1.5);
      plot.marker(x[i], s.rate[i], color, 4);
    }
    legend.push_back({s.label, color});
  }
  legend.push_back({"bars: Wilson 95 % interval", {90, 90, 90, 255}});
  plot.legend(legend, font - 1);
  return img;
}

Image failure_map(const std::string& title, const std::vector<MapPoint>& contacts,
                  const std::optional<MapPoint>& start, int width, int height) {
  Image img(width, height, {246, 247, 249, 255});
  Canvas c(img);
  std::vector<double> x, y;
  if (start) {
    x.push_back(start->x);
    y.push_back(start->y);
  }
  for (const MapPoint& p : contacts) {
    x.push_back(p.x);
    y.push_back(p.y);
  }
  Range xr = nice_range(x, 5, 1), yr = nice_range(y, 5, 1);
  xr = {xr.lo - 0.25, xr.hi + 0.25};
  yr = {yr.lo - 0.25, yr.hi + 0.25};
  const int font = std::clamp(height / 55, 11, 18);
  const Rect area =
      Plot::inner_area({0, 0, static_cast<double>(width), static_cast<double>(height)}, font);
  Plot::equal_aspect(area, xr, yr);
  Plot plot(c, area, xr, yr);
  plot.axes(title, "x [m]", "y [m]", font);
  const Rgba red{220, 20, 20, 200}, grey{120, 120, 120, 255};
  for (const MapPoint& p : contacts) plot.marker(p.x, p.y, red, 3);
  std::vector<LegendEntry> legend = {{"first contact of a failed run", red}};
  if (start) {
    plot.marker(start->x, start->y, grey, 6);
    legend.push_back({"start", grey});
  }
  plot.legend(legend, font - 1);
  return img;
}

}  // namespace snookie::render
