#include "plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace snookie::render {
namespace {

double tick_step(const Range& r, int target) {
  const double span = r.hi - r.lo;
  if (!(span > 0) || !std::isfinite(span)) return 1;
  const double raw = span / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * 0.999) return m * p;
  }
  return 10 * p;
}

const Rgba kFrame{60, 60, 60, 255};
const Rgba kGrid{225, 228, 232, 255};
const Rgba kText{30, 30, 30, 255};

}  // namespace

std::vector<double> nice_ticks(const Range& r, int target) {
  const double step = tick_step(r, target);
  std::vector<double> ticks;
  const double first = std::ceil(r.lo / step - 1e-9) * step;
  for (double t = first; t <= r.hi + step * 1e-9 && ticks.size() < 100; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

Range nice_range(const std::vector<const std::vector<double>*>& values, int target,
                 double min_span) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto* v : values) {
    for (double x : *v) {
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (!std::isfinite(lo)) return {0, 1};
  if (hi - lo < min_span) {
    const double c = (lo + hi) / 2;
    lo = c - min_span / 2;
    hi = c + min_span / 2;
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = std::max(1e-9, 0.05 * std::abs(lo));
    lo -= pad;
    hi += pad;
  }
  const double step = tick_step({lo, hi}, target);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

Range nice_range(const std::vector<double>& values, int target, double min_span) {
  return nice_range(std::vector<const std::vector<double>*>{&values}, target, min_span);
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < step * 1e-6) value = 0;
  return fmt::format("{:.{}f}", value, decimals);
}

Plot::Plot(Canvas& canvas, const Rect& area, Range x, Range y)
    : canvas_(canvas), area_(area), x_(x), y_(y) {
  if (!(x_.hi > x_.lo)) x_.hi = x_.lo + 1;
  if (!(y_.hi > y_.lo)) y_.hi = y_.lo + 1;
}

Rect Plot::inner_area(const Rect& panel, int font_px) {
  return {panel.x0 + 4.6 * font_px, panel.y0 + 2.0 * font_px, panel.x1 - 1.0 * font_px,
          panel.y1 - 3.0 * font_px};
}

void Plot::equal_aspect(const Rect& area, Range& x, Range& y) {
  const double sx = (x.hi - x.lo) / area.width(), sy = (y.hi - y.lo) / area.height();
  if (sx > sy) {
    const double c = (y.lo + y.hi) / 2, h = sx * area.height() / 2;
    y = {c - h, c + h};
  } else {
    const double c = (x.lo + x.hi) / 2, h = sy * area.width() / 2;
    x = {c - h, c + h};
  }
}

Vec2 Plot::to_pixel(double x, double y) const {
  return {area_.x0 + (x - x_.lo) / (x_.hi - x_.lo) * area_.width(),
          area_.y1 - (y - y_.lo) / (y_.hi - y_.lo) * area_.height()};
}

void Plot::axes(const std::string& title, const std::string& x_label, const std::string& y_label,
                int font_px) {
  canvas_.fill_rect(area_, {255, 255, 255, 255});
  const double xs = tick_step(x_, 5), ys = tick_step(y_, 5);
  for (double t : nice_ticks(x_)) {
    const Vec2 p = to_pixel(t, y_.lo);
    canvas_.line({p.x, area_.y0}, {p.x, area_.y1}, 1, kGrid);
    canvas_.line({p.x, area_.y1}, {p.x, area_.y1 + 4}, 1, kFrame);
    canvas_.text(tick_label(t, xs), {p.x, area_.y1 + 5 + font_px}, font_px, kText, Anchor::kCenter);
  }
  for (double t : nice_ticks(y_)) {
    const Vec2 p = to_pixel(x_.lo, t);
    canvas_.line({area_.x0, p.y}, {area_.x1, p.y}, 1, kGrid);
    canvas_.line({area_.x0 - 4, p.y}, {area_.x0, p.y}, 1, kFrame);
    canvas_.text(tick_label(t, ys), {area_.x0 - 6, p.y + font_px * 0.35}, font_px, kText,
                 Anchor::kRight);
  }
  canvas_.stroke_rect(area_, 1, kFrame);
  if (!title.empty()) {
    canvas_.text(title, {(area_.x0 + area_.x1) / 2, area_.y0 - 0.5 * font_px}, font_px + 1, kText,
                 Anchor::kCenter);
  }
  if (!x_label.empty()) {
    canvas_.text(x_label, {(area_.x0 + area_.x1) / 2, area_.y1 + 2.3 * font_px}, font_px, kText,
                 Anchor::kCenter);
  }
  if (!y_label.empty()) {
    canvas_.text(y_label, {area_.x0 - 3.6 * font_px, (area_.y0 + area_.y1) / 2}, font_px, kText,
                 Anchor::kCenter, true);
  }
}

void Plot::series(const std::vector<double>& x, const std::vector<double>& y, Rgba color,
                  double width) {
  series(x, y, std::vector<Rgba>(x.size(), color), width);
}

void Plot::series(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<Rgba>& colors, double width) {
  canvas_.set_clip(area_);
  const size_t n = std::min({x.size(), y.size(), colors.size() + 1});
  for (size_t i = 1; i < n; ++i) {
    if (!std::isfinite(x[i - 1] + y[i - 1] + x[i] + y[i])) continue;
    canvas_.line(to_pixel(x[i - 1], y[i - 1]), to_pixel(x[i], y[i]), width, colors[i - 1]);
  }
  canvas_.clear_clip();
}

void Plot::vline(double x, Rgba color, const std::string& label, double width) {
  const Vec2 p = to_pixel(x, y_.lo);
  if (p.x < area_.x0 || p.x > area_.x1) return;
  canvas_.line({p.x, area_.y0}, {p.x, area_.y1}, width, color);
  if (!label.empty()) canvas_.text(label, {p.x + 4, area_.y0 + 14}, 12, color);
}

void Plot::hline(double y, Rgba color, double width) {
  const Vec2 p = to_pixel(x_.lo, y);
  if (p.y < area_.y0 || p.y > area_.y1) return;
  canvas_.line({area_.x0, p.y}, {area_.x1, p.y}, width, color);
}

void Plot::segment(double x0, double y0, double x1, double y1, Rgba color, double width) {
  canvas_.set_clip(area_);
  canvas_.line(to_pixel(x0, y0), to_pixel(x1, y1), width, color);
  canvas_.clear_clip();
}

void Plot::marker(double x, double y, Rgba color, double radius_px) {
  canvas_.set_clip(area_);
  canvas_.disc(to_pixel(x, y), radius_px + 1, {255, 255, 255, 255});
  canvas_.disc(to_pixel(x, y), radius_px, color);
  canvas_.clear_clip();
}

void Plot::legend(const std::vector<LegendEntry>& entries, int font_px) {
  double w = 0;
  for (const auto& e : entries) w = std::max(w, canvas_.text_width(e.label, font_px));
  const double row = font_px * 1.4;
  const Rect box{area_.x1 - w - 40, area_.y0 + 6, area_.x1 - 6,
                 area_.y0 + 10 + row * static_cast<double>(entries.size())};
  canvas_.fill_rect(box, {255, 255, 255, 220});
  canvas_.stroke_rect(box, 1, kGrid);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = box.y0 + row * (static_cast<double>(i) + 0.5) + 3;
    canvas_.line({box.x0 + 6, y}, {box.x0 + 24, y}, 2.5, entries[i].color);
    canvas_.text(entries[i].label, {box.x0 + 30, y + font_px * 0.35}, font_px, kText);
  }
}

}  // namespace snookie::render
