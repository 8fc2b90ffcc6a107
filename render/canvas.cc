#include "canvas.h"

#include <algorithm>
#include <cmath>

namespace snookie::render {

Rgba mix(Rgba a, Rgba b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto m = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (y - x) * t));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

Canvas::Canvas(Image& image, const Font& font) : image_(image), font_(font) {}

void Canvas::blend(int x, int y, Rgba c, double coverage) {
  if (!image_.contains(x, y)) return;
  if (has_clip_ &&
      (x + 0.5 < clip_.x0 || x + 0.5 > clip_.x1 || y + 0.5 < clip_.y0 || y + 0.5 > clip_.y1))
    return;
  const double alpha = std::clamp(coverage, 0.0, 1.0) * c.a / 255.0;
  if (alpha <= 0) return;
  Rgba& p = image_.at(x, y);
  auto m = [alpha](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>(std::lround(dst + (src - dst) * alpha));
  };
  p = {m(p.r, c.r), m(p.g, c.g), m(p.b, c.b),
       static_cast<std::uint8_t>(std::max<int>(p.a, std::lround(255 * alpha)))};
}

void Canvas::fill(Rgba c) {
  for (int y = 0; y < image_.height(); ++y) {
    for (int x = 0; x < image_.width(); ++x) image_.at(x, y) = c;
  }
}

void Canvas::fill_rect(const Rect& r, Rgba c) {
  // Partial coverage at the edges keeps sub-pixel rectangles honest.
  const int x0 = static_cast<int>(std::floor(r.x0)), x1 = static_cast<int>(std::ceil(r.x1));
  const int y0 = static_cast<int>(std::floor(r.y0)), y1 = static_cast<int>(std::ceil(r.y1));
  for (int y = std::max(0, y0); y < std::min(image_.height(), y1); ++y) {
    const double cy = std::min(r.y1, y + 1.0) - std::max(r.y0, static_cast<double>(y));
    for (int x = std::max(0, x0); x < std::min(image_.width(), x1); ++x) {
      const double cx = std::min(r.x1, x + 1.0) - std::max(r.x0, static_cast<double>(x));
      blend(x, y, c, cx * cy);
    }
  }
}

void Canvas::stroke_rect(const Rect& r, double width, Rgba c) {
  line({r.x0, r.y0}, {r.x1, r.y0}, width, c);
  line({r.x1, r.y0}, {r.x1, r.y1}, width, c);
  line({r.x1, r.y1}, {r.x0, r.y1}, width, c);
  line({r.x0, r.y1}, {r.x0, r.y0}, width, c);
}

void Canvas::line(Vec2 a, Vec2 b, double width, Rgba c) {
  // Coverage from the distance of each pixel centre to the segment: a capsule of radius w/2
  // with a one-pixel ramp.
  const double h = width / 2;
  const int x0 = static_cast<int>(std::floor(std::min(a.x, b.x) - h - 1));
  const int x1 = static_cast<int>(std::ceil(std::max(a.x, b.x) + h + 1));
  const int y0 = static_cast<int>(std::floor(std::min(a.y, b.y) - h - 1));
  const int y1 = static_cast<int>(std::ceil(std::max(a.y, b.y) + h + 1));
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  for (int y = std::max(0, y0); y <= std::min(image_.height() - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(image_.width() - 1, x1); ++x) {
      const double px = x + 0.5 - a.x, py = y + 0.5 - a.y;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      blend(x, y, c, h + 0.5 - d);
    }
  }
}

void Canvas::polyline(const std::vector<Vec2>& points, double width, Rgba c) {
  for (size_t i = 1; i < points.size(); ++i) line(points[i - 1], points[i], width, c);
}

void Canvas::disc(Vec2 centre, double radius, Rgba c) {
  const int x0 = static_cast<int>(std::floor(centre.x - radius - 1));
  const int x1 = static_cast<int>(std::ceil(centre.x + radius + 1));
  const int y0 = static_cast<int>(std::floor(centre.y - radius - 1));
  const int y1 = static_cast<int>(std::ceil(centre.y + radius + 1));
  for (int y = std::max(0, y0); y <= std::min(image_.height() - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(image_.width() - 1, x1); ++x) {
      blend(x, y, c, radius + 0.5 - std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y));
    }
  }
}

double Canvas::text_width(std::string_view utf8, int pixel_height) const {
  return font_.text_width(utf8, pixel_height);
}

void Canvas::text(std::string_view utf8, Vec2 at, int pixel_height, Rgba c, Anchor anchor,
                  bool vertical) {
  const double w = text_width(utf8, pixel_height);
  const double shift = anchor == Anchor::kLeft ? 0 : anchor == Anchor::kCenter ? w / 2 : w;
  // Pen position along the text direction; vertical text runs upwards (−y).
  double pen = -shift;
  const std::vector<char32_t> cps = decode_utf8(utf8);
  for (size_t i = 0; i < cps.size(); ++i) {
    const Glyph& g = font_.glyph(cps[i], pixel_height);
    const int pen_px = static_cast<int>(std::lround(pen));
    for (int gy = 0; gy < g.height; ++gy) {
      for (int gx = 0; gx < g.width; ++gx) {
        const unsigned char cov =
            g.coverage[static_cast<size_t>(gy) * static_cast<size_t>(g.width) +
                       static_cast<size_t>(gx)];
        if (cov == 0) continue;
        const int u = pen_px + g.x_offset + gx;  // along the text
        const int v = g.y_offset + gy;           // below the baseline
        const int x = vertical ? static_cast<int>(std::lround(at.x)) + v
                               : static_cast<int>(std::lround(at.x)) + u;
        const int y = vertical ? static_cast<int>(std::lround(at.y)) - u
                               : static_cast<int>(std::lround(at.y)) + v;
        blend(x, y, c, cov / 255.0);
      }
    }
    pen += g.advance;
    if (i + 1 < cps.size()) pen += font_.kerning(cps[i], cps[i + 1], pixel_height);
  }
}

}  // namespace snookie::render
