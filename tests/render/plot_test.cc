#include "render/plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::render {
namespace {

TEST(Plot, NiceTicksAreRoundAndInside) {
  const std::vector<double> t = nice_ticks({0.0, 10.0}, 5);
  ASSERT_EQ(t.size(), 6U);  // 0, 2, ..., 10
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 2.0 * static_cast<double>(i), 1e-12);
  // The step is the smallest of 1, 2, 5 × 10^k that is at least span/target (0.011 here).
  const std::vector<double> u = nice_ticks({-0.013, 0.042}, 5);
  ASSERT_EQ(u.size(), 3U);  // 0, 0.02, 0.04
  EXPECT_NEAR(u[1] - u[0], 0.02, 1e-15);
  EXPECT_GE(u.front(), -0.013);
  EXPECT_LE(u.back(), 0.042);
  const Range r = nice_range(std::vector<double>{0.3, 4.7, -1.2});  // step 2 (≥ 5.9/5)
  EXPECT_DOUBLE_EQ(r.lo, -2);
  EXPECT_DOUBLE_EQ(r.hi, 6);
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(-3, 1), "-3");
}

// y = sin(t) on [0, 2π] in a plot of known data rectangle: the curve's topmost ink is at
// t = π/2 and its lowest at 3π/2, at the pixels the linear map gives.
TEST(Plot, SineExtremesLandAtTheExpectedPixels) {
  Image img(640, 400);
  Canvas canvas(img);
  const Rect area{80, 40, 600, 340};
  Plot plot(canvas, area, {0, 2 * M_PI}, {-1.25, 1.25});
  plot.axes("sine", "t", "y");
  std::vector<double> t, y;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(2 * M_PI * i / 2000);
    y.push_back(std::sin(t.back()));
  }
  const Rgba red{220, 0, 0, 255};
  plot.series(t, y, red, 2.0);

  auto is_red = [&](int x, int yy) {
    const Rgba p = img.at(x, yy);
    return p.r > 150 && p.g < 90 && p.b < 90;
  };
  int top = img.height(), bottom = -1;
  double top_x = 0, bottom_x = 0;
  int top_n = 0, bottom_n = 0;
  for (int yy = 0; yy < img.height(); ++yy) {
    for (int x = 0; x < img.width(); ++x) {
      if (!is_red(x, yy)) continue;
      if (yy < top) {
        top = yy;
        top_x = 0;
        top_n = 0;
      }
      if (yy == top) {
        top_x += x + 0.5;
        ++top_n;
      }
      if (yy > bottom) {
        bottom = yy;
        bottom_x = 0;
        bottom_n = 0;
      }
      if (yy == bottom) {
        bottom_x += x + 0.5;
        ++bottom_n;
      }
    }
  }
  ASSERT_GT(top_n, 0);
  ASSERT_GT(bottom_n, 0);
  const double sx = area.width() / (2 * M_PI), sy = area.height() / 2.5;
  const double x_max = area.x0 + M_PI / 2 * sx, x_min = area.x0 + 3 * M_PI / 2 * sx;
  const double y_max = area.y1 - (1 + 1.25) * sy, y_min = area.y1 - (-1 + 1.25) * sy;
  EXPECT_NEAR(top_x / top_n, x_max, 2.0);
  EXPECT_NEAR(bottom_x / bottom_n, x_min, 2.0);
  // The 2-px line reaches one pixel beyond the curve (plus the antialiasing ramp).
  EXPECT_NEAR(top + 0.5, y_max - 1, 1.0);
  EXPECT_NEAR(bottom + 0.5, y_min + 1, 1.0);
  // Nothing red outside the data rectangle.
  for (int yy = 0; yy < img.height(); ++yy) {
    for (int x = 0; x < img.width(); ++x) {
      if (x < area.x0 - 1 || x > area.x1 + 1 || yy < area.y0 - 1 || yy > area.y1 + 1) {
        ASSERT_FALSE(is_red(x, yy)) << x << "," << yy;
      }
    }
  }
}

TEST(Plot, TextIsDrawnWithTheFont) {
  Image img(200, 60);
  Canvas canvas(img);
  canvas.text("Snookie", {10, 40}, 24, {0, 0, 0, 255});
  int dark = 0, x_max = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (img.at(x, y).r < 128) {
        ++dark;
        x_max = std::max(x_max, x);
      }
    }
  }
  EXPECT_GT(dark, 100);
  // The ink ends where the advance widths say.
  EXPECT_NEAR(x_max, 10 + canvas.text_width("Snookie", 24), 3.0);
}

}  // namespace
}  // namespace snookie::render
