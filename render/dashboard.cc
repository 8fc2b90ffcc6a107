#include "dashboard.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/nearest_surface.h"
#include "scene_builder.h"

namespace snookie::render {
namespace {

const Rgba kObstacle{150, 135, 120, 255};
const Rgba kPath{20, 90, 200, 255};
const Rgba kNow{220, 30, 30, 255};
const Rgba kText{25, 25, 25, 255};

std::vector<double> scaled(const std::vector<double>& v, double k, double offset = 0) {
  std::vector<double> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = k * (v[i] - offset);
  return out;
}

std::vector<double> head(const std::vector<double>& v, size_t n) {
  return std::vector<double>(v.begin(), v.begin() + static_cast<long>(std::min(n, v.size())));
}

struct Panel {
  Rect area;
  Range x, y;
};

struct Layout {
  std::vector<Panel> panels;  // 9: three path planes, then six time plots
  Rect title;
};

const char* kPlaneNames[3] = {"x [m]", "y [m]", "z [m]"};
const int kPlanes[3][2] = {{0, 1}, {0, 2}, {1, 2}};

std::vector<double> coordinate(const RunRecord& run, int axis) {
  return run.trajectory.column(axis == 0 ? "x_m" : axis == 1 ? "y_m" : "z_m");
}

// The six time series: roll, pitch, yaw [deg], depth [m], forward speed [m/s], and per sensor
// U − U(0) [mV].
struct TimeSeries {
  std::string title, y_label;
  std::vector<std::vector<double>> values;
  std::vector<std::string> labels;
  double min_span = 0;  // of the y axis, in its unit
};

std::vector<TimeSeries> time_series(const RunRecord& run) {
  const Table& tr = run.trajectory;
  const double deg = 180 / M_PI;
  std::vector<TimeSeries> s;
  s.push_back({"roll", "roll [deg]", {scaled(tr.column("roll_rad"), deg)}, {}, 2});
  s.push_back({"pitch", "pitch [deg]", {scaled(tr.column("pitch_rad"), deg)}, {}, 2});
  s.push_back({"yaw", "yaw [deg]", {scaled(tr.column("yaw_rad"), deg)}, {}, 10});
  s.push_back({"depth", "depth [m]", {scaled(tr.column("z_m"), -1)}, {}, 0.2});
  s.push_back({"forward speed", "u [m/s]", {tr.column("u_m_s")}, {}, 0.1});
  TimeSeries u{"sensor voltages", "U - U(0) [mV]", {}, {}, 2};
  for (const model::Sensor& x : run.model.vehicle.sensors) {
    const std::string col = "U_" + x.name + "_V";
    if (!tr.has(col)) continue;
    const std::vector<double>& c = tr.column(col);
    u.values.push_back(scaled(c, 1e3, c.front()));
    u.labels.push_back(x.name);
  }
  s.push_back(std::move(u));
  return s;
}

Layout layout(const RunRecord& run, const DashboardOptions& o,
              const std::vector<TimeSeries>& series) {
  Layout l;
  const double top = std::max(30.0, o.height * 0.05);
  l.title = {0, 0, static_cast<double>(o.width), top};
  const double cw = o.width / 3.0, ch = (o.height - top) / 3.0;
  const int font = std::clamp(o.height / 75, 10, 16);
  for (int p = 0; p < 3; ++p) {
    const Rect cell{p * cw, top, (p + 1) * cw, top + ch};
    Panel panel;
    panel.area = Plot::inner_area(cell, font);
    panel.x = nice_range(coordinate(run, kPlanes[p][0]));
    panel.y = nice_range(coordinate(run, kPlanes[p][1]));
    // Metres equally long on both axes, with room around the path.
    panel.x = {panel.x.lo - 0.3, panel.x.hi + 0.3};
    panel.y = {panel.y.lo - 0.3, panel.y.hi + 0.3};
    Plot::equal_aspect(panel.area, panel.x, panel.y);
    l.panels.push_back(panel);
  }
  const std::vector<double>& t = run.trajectory.column("t_s");
  for (size_t k = 0; k < series.size(); ++k) {
    const int row = 1 + static_cast<int>(k) / 3, col = static_cast<int>(k) % 3;
    const Rect cell{col * cw, top + row * ch, (col + 1) * cw, top + (row + 1) * ch};
    std::vector<const std::vector<double>*> vs;
    for (const auto& v : series[k].values) vs.push_back(&v);
    l.panels.push_back({Plot::inner_area(cell, font),
                        {t.front(), t.back()},
                        nice_range(vs, 5, series[k].min_span)});
  }
  return l;
}

void draw_axes(Image& img, const RunRecord& run, const Layout& l,
               const std::vector<TimeSeries>& series, int font) {
  Canvas c(img);
  const math::Vec3 start = run.position(0);
  for (int p = 0; p < 3; ++p) {
    Plot plot(c, l.panels[static_cast<size_t>(p)].area, l.panels[static_cast<size_t>(p)].x,
              l.panels[static_cast<size_t>(p)].y);
    const char* names[3] = {"top view (x-y)", "side view (x-z)", "front view (y-z)"};
    plot.axes(names[p], kPlaneNames[kPlanes[p][0]], kPlaneNames[kPlanes[p][1]], font);
    shade_obstacle_sections(c, plot, run.model, kPlanes[p][0], kPlanes[p][1], start);
    c.stroke_rect(plot.area(), 1, {60, 60, 60, 255});
  }
  for (size_t k = 0; k < series.size(); ++k) {
    const Panel& pn = l.panels[3 + k];
    Plot plot(c, pn.area, pn.x, pn.y);
    plot.axes(series[k].title, "t [s]", series[k].y_label, font);
  }
}

}  // namespace

Rgba series_color(size_t i) {
  const Rgba palette[] = {{31, 119, 180, 255},  {255, 127, 14, 255},  {44, 160, 44, 255},
                          {214, 39, 40, 255},   {148, 103, 189, 255}, {140, 86, 75, 255},
                          {227, 119, 194, 255}, {90, 90, 90, 255},    {188, 189, 34, 255},
                          {23, 190, 207, 255}};
  return palette[i % 10];
}

void shade_obstacle_sections(Canvas& canvas, const Plot& plot, const model::Model& model, int h,
                             int v, const math::Vec3& through) {
  if (model.obstacles.empty()) return;
  const Rect a = plot.area();
  const Range xr = plot.x_range(), yr = plot.y_range();
  for (int py = static_cast<int>(std::floor(a.y0)); py < static_cast<int>(std::ceil(a.y1)); ++py) {
    for (int px = static_cast<int>(std::floor(a.x0)); px < static_cast<int>(std::ceil(a.x1));
         ++px) {
      math::Vec3 p = through;
      p[h] = xr.lo + (px + 0.5 - a.x0) / a.width() * (xr.hi - xr.lo);
      p[v] = yr.lo + (a.y1 - (py + 0.5)) / a.height() * (yr.hi - yr.lo);
      // Signed distance in pixels: a one-pixel antialiased edge.
      double d = std::numeric_limits<double>::infinity();
      for (const geometry::Obstacle& o : model.obstacles)
        d = std::min(d, geometry::nearest_surface(o.shape, p).distance);
      const double pixel = (xr.hi - xr.lo) / a.width();
      const double cover = std::clamp(0.5 - d / pixel, 0.0, 1.0);
      if (cover > 0) canvas.blend(px, py, kObstacle, cover);
    }
  }
}

struct DashboardAnimator::Parts {
  std::vector<TimeSeries> series;
  Layout layout;
  std::vector<double> path[3][2];  // per path plane, its horizontal and vertical coordinates
  std::vector<Rgba> colors;        // per sample, its phase's
};

DashboardAnimator::DashboardAnimator(const RunRecord& run, const DashboardOptions& o)
    : run_(run), options_(o), background_(o.width, o.height, {246, 247, 249, 255}) {
  auto parts = std::make_unique<Parts>();
  parts->series = time_series(run);
  parts->layout = layout(run, o, parts->series);
  for (int p = 0; p < 3; ++p) {
    for (int k = 0; k < 2; ++k) parts->path[p][k] = coordinate(run, kPlanes[p][k]);
  }
  for (size_t i = 0; i < run.samples(); ++i) parts->colors.push_back(phase_color(run.phase(i)));
  draw_axes(background_, run, parts->layout, parts->series, std::clamp(o.height / 75, 10, 16));
  parts_ = std::move(parts);
}

DashboardAnimator::~DashboardAnimator() = default;

Image DashboardAnimator::frame(double t_until) const {
  Image img = background_;
  Canvas c(img);
  const std::vector<TimeSeries>& series = parts_->series;
  const Layout& l = parts_->layout;
  const size_t n = run_.index_at(t_until) + 1;
  const std::vector<double> t = head(run_.trajectory.column("t_s"), n);
  const std::vector<Rgba> colors(parts_->colors.begin(),
                                 parts_->colors.begin() + static_cast<long>(n));
  for (int p = 0; p < 3; ++p) {
    const Panel& pn = l.panels[static_cast<size_t>(p)];
    Plot plot(c, pn.area, pn.x, pn.y);
    const std::vector<double> x = head(parts_->path[p][0], n), y = head(parts_->path[p][1], n);
    plot.series(x, y, colors, 2.0);
    plot.marker(x.back(), y.back(), kNow, 4);
  }
  for (size_t k = 0; k < series.size(); ++k) {
    const Panel& pn = l.panels[3 + k];
    Plot plot(c, pn.area, pn.x, pn.y);
    std::vector<LegendEntry> legend;
    for (size_t j = 0; j < series[k].values.size(); ++j) {
      const Rgba col = series[k].values.size() == 1 ? kPath : series_color(j);
      plot.series(t, head(series[k].values[j], n), col, 1.5);
      if (j < series[k].labels.size()) legend.push_back({series[k].labels[j], col});
    }
    if (t.back() < run_.time(run_.samples() - 1)) plot.vline(t.back(), kNow);
    if (!legend.empty() && legend.size() <= 8) plot.legend(legend, 11);
  }
  const int font = std::clamp(options_.height / 50, 12, 22);
  c.text(
      fmt::format("{}   t = {:.2f} s   {}   outcome: {}", run_.name, t.back(),
                  phase_label(run_.phase(n - 1)), run_.summary.value("outcome", std::string("?"))),
      {16, l.title.y1 * 0.7}, font, kText);
  return img;
}

Image dashboard(const RunRecord& run, double t_until, const DashboardOptions& o) {
  return DashboardAnimator(run, o).frame(t_until);
}

Image path_plot(const RunRecord& run, int width, int height) {
  Image img(width, height, {246, 247, 249, 255});
  Canvas c(img);
  const std::vector<double>& x = run.trajectory.column("x_m");
  const std::vector<double>& y = run.trajectory.column("y_m");
  Range xr = nice_range(x), yr = nice_range(y);
  xr = {xr.lo - 0.5, xr.hi + 0.5};
  yr = {yr.lo - 0.5, yr.hi + 0.5};
  const int font = std::clamp(height / 55, 11, 18);
  const Rect area =
      Plot::inner_area({0, 0, static_cast<double>(width), static_cast<double>(height)}, font);
  Plot::equal_aspect(area, xr, yr);
  Plot plot(c, area, xr, yr);
  plot.axes(run.name + ": path seen from above", "x [m]", "y [m]", font);
  shade_obstacle_sections(c, plot, run.model, 0, 1, run.position(0));
  std::vector<Rgba> colors;
  for (size_t i = 0; i < run.samples(); ++i) colors.push_back(phase_color(run.phase(i)));
  plot.series(x, y, colors, 2.5);
  const Rgba start_color{150, 150, 150, 255};
  plot.marker(x.front(), y.front(), start_color, 5);
  std::vector<LegendEntry> legend = {{"cruise", phase_color(0)},
                                     {"reverse", phase_color(1)},
                                     {"turn", phase_color(2)},
                                     {"start", start_color}};
  const nlohmann::json& s = run.summary;
  auto at = [](const nlohmann::json& a, int i) {
    return a.at(static_cast<size_t>(i)).get<double>();
  };
  if (s.contains("avoidance")) {
    bool any = false;
    for (const nlohmann::json& e : s["avoidance"]["events"]) {
      if (e.at("phase") != "reverse") continue;
      any = true;
      const nlohmann::json& p = e.at("position_m");
      const double L = 0.5;
      // A direction of the event as a segment of length L from its position, seen from above.
      auto arrow = [&](const char* key, Rgba color) {
        if (!e.contains(key)) return;
        const nlohmann::json& d = e[key];
        const double n = std::hypot(at(d, 0), at(d, 1));
        if (n > 0)
          plot.segment(at(p, 0), at(p, 1), at(p, 0) + L * at(d, 0) / n, at(p, 1) + L * at(d, 1) / n,
                       color, 2.5);
      };
      arrow("estimated_direction", {230, 170, 0, 255});
      arrow("true_direction", {30, 160, 60, 255});
      plot.marker(at(p, 0), at(p, 1), {230, 170, 0, 255}, 5);
    }
    if (any) {
      legend.push_back({"detection, estimated wall direction", {230, 170, 0, 255}});
      legend.push_back({"true wall direction", {30, 160, 60, 255}});
    }
    if (s["avoidance"].contains("stop_point_m") && s["avoidance"]["stop_point_m"].is_array()) {
      const nlohmann::json& p = s["avoidance"]["stop_point_m"];
      plot.marker(at(p, 0), at(p, 1), {20, 20, 20, 255}, 4);
      legend.push_back({"full stop", {20, 20, 20, 255}});
    }
  }
  if (s.contains("first_contact") && s["first_contact"].is_object()) {
    const nlohmann::json& p = s["first_contact"]["point_m"];
    plot.marker(at(p, 0), at(p, 1), {220, 20, 20, 255}, 6);
    legend.push_back({"first contact", {220, 20, 20, 255}});
  }
  plot.legend(legend, font - 1);
  return img;
}

Image trace_plot(const std::string& title, const std::string& y_label, const std::vector<double>& t,
                 const std::vector<Trace>& traces, const std::string& marker_label, int width,
                 int height) {
  Image img(width, height, {246, 247, 249, 255});
  Canvas c(img);
  std::vector<const std::vector<double>*> vs;
  for (const Trace& tr : traces) vs.push_back(tr.values);
  const int font = std::clamp(height / 45, 11, 18);
  const Rect area =
      Plot::inner_area({0, 0, static_cast<double>(width), static_cast<double>(height)}, font);
  Plot plot(c, area, {t.front(), t.back()}, nice_range(vs));
  plot.axes(title, "t [s]", y_label, font);
  plot.vline(0, {120, 120, 120, 255}, marker_label);
  std::vector<LegendEntry> legend;
  for (const Trace& tr : traces) {
    plot.series(t, *tr.values, tr.color, 2.0);
    legend.push_back({tr.label, tr.color});
  }
  plot.legend(legend, font - 1);
  return img;
}

}  // namespace snookie::render
