#include "render/dashboard.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::render {
namespace {

// A wall x = 1 facing −x and a cylinder of radius 0.5 around the z axis at (−1, 0): in the
// x–y section the wall shades every pixel right of x = 1 and the cylinder a disc, at the
// pixels the plot's linear map gives.
TEST(Dashboard, ObstacleSectionsAreShadedWhereTheGeometryIs) {
  model::Model m;
  world::Wall w;
  w.point = {1, 0, 0};
  w.normal = -math::Vec3::UnitX();
  world::Cylinder c;
  c.center = {-1, 0, 0};
  c.axis = math::Vec3::UnitZ();
  c.radius = 0.5;
  c.length = 4;
  m.obstacles = {{"wall", w}, {"pillar", c}};

  Image img(500, 300, {255, 255, 255, 255});
  Canvas canvas(img);
  const Rect area{0, 0, 500, 300};
  Plot plot(canvas, area, {-2.5, 2.5}, {-1.5, 1.5});  // 100 px per metre on both axes
  shade_obstacle_sections(canvas, plot, m, 0, 1, math::Vec3::Zero());

  auto shaded = [&](double x, double y) {
    const Vec2 p = plot.to_pixel(x, y);
    return img.at(static_cast<int>(p.x), static_cast<int>(p.y)).r < 200;
  };
  for (double y : {-1.2, 0.0, 1.3}) {
    EXPECT_TRUE(shaded(1.03, y));
    EXPECT_FALSE(shaded(0.97, y));
  }
  EXPECT_TRUE(shaded(-1, 0));
  EXPECT_TRUE(shaded(-1.46, 0));
  EXPECT_FALSE(shaded(-1.54, 0));
  EXPECT_TRUE(shaded(-1, 0.46));
  EXPECT_FALSE(shaded(-1, 0.54));
  EXPECT_FALSE(shaded(0, 0));
  // The shaded area matches wall strip plus disc: 1.5 m × 3 m + π·0.25 m², at 1e4 px per m².
  double n = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) n += (255 - img.at(x, y).r) / (255.0 - 150.0);
  }
  EXPECT_NEAR(n / 1e4, 1.5 * 3 + M_PI * 0.25, 0.01);
}

}  // namespace
}  // namespace snookie::render
