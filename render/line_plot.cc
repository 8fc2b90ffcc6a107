#include "line_plot.h"

#include <algorithm>
#include <cmath>

#include "dashboard.h"
#include "plot.h"

namespace snookie::render {

Image line_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                const std::vector<LineSeries>& series, double reference, int width, int height) {
  Image img(width, height, {246, 247, 249, 255});
  Canvas c(img);
  std::vector<const std::vector<double>*> xs, ys;
  for (const LineSeries& s : series) {
    xs.push_back(&s.x);
    ys.push_back(&s.y);
  }
  std::vector<double> ref;
  if (std::isfinite(reference)) ref.push_back(reference);
  ys.push_back(&ref);
  const Range xr = nice_range(xs), yr = nice_range(ys);
  const int font = std::clamp(height / 50, 11, 18);
  const Rect area =
      Plot::inner_area({0, 0, static_cast<double>(width), static_cast<double>(height)}, font);
  Plot plot(c, area, xr, yr);
  plot.axes(title, x_label, y_label, font);
  if (std::isfinite(reference)) plot.hline(reference, {90, 90, 90, 255});
  std::vector<LegendEntry> legend;
  for (size_t k = 0; k < series.size(); ++k) {
    const LineSeries& s = series[k];
    const Rgba color = series_color(k);
    if (!s.dashed) plot.series(s.x, s.y, color, 2);
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.y[i])) plot.marker(s.x[i], s.y[i], color, s.dashed ? 4 : 3);
    legend.push_back({s.label, color});
  }
  plot.legend(legend, font - 1);
  return img;
}

}  // namespace snookie::render
