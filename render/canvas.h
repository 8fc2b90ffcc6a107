// Anti-aliased 2-D drawing on an Image, in pixel coordinates (x right, y down; the centre of
// pixel (i, j) is at (i + 0.5, j + 0.5)). Plots, dashboards and on-screen labels use it.
#pragma once

#include <string_view>
#include <vector>

#include "font.h"
#include "image.h"

namespace snookie::render {

struct Vec2 {
  double x = 0, y = 0;
};

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // left, top, right, bottom [px]
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

enum class Anchor { kLeft, kCenter, kRight };  // horizontal, relative to the point given

class Canvas {
 public:
  explicit Canvas(Image& image, const Font& font = Font::standard());

  Image& image() { return image_; }
  const Font& font() const { return font_; }

  void fill(Rgba c);
  void fill_rect(const Rect& r, Rgba c);
  void stroke_rect(const Rect& r, double width, Rgba c);
  // A segment of the given width [px] with round caps; clipped to `clip` when set.
  void line(Vec2 a, Vec2 b, double width, Rgba c);
  void polyline(const std::vector<Vec2>& points, double width, Rgba c);
  void disc(Vec2 centre, double radius, Rgba c);
  // Text with its baseline through `at`; vertical text reads bottom to top.
  void text(std::string_view utf8, Vec2 at, int pixel_height, Rgba c, Anchor anchor = Anchor::kLeft,
            bool vertical = false);
  double text_width(std::string_view utf8, int pixel_height) const;

  void set_clip(const Rect& r) {
    clip_ = r;
    has_clip_ = true;
  }
  void clear_clip() { has_clip_ = false; }

  // Alpha-blends c into one pixel with the given coverage in [0, 1].
  void blend(int x, int y, Rgba c, double coverage);

 private:
  Image& image_;
  const Font& font_;
  Rect clip_;
  bool has_clip_ = false;
};

// Linear mix of two colours, t in [0, 1].
Rgba mix(Rgba a, Rgba b, double t);

}  // namespace snookie::render
