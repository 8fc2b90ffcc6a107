#include "render/dashboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace snookie::render {
namespace {

// A wall x = 1 facing −x and a cylinder of radius 0.5 around the z axis at (−1, 0): in the
// x–y section the wall shades every pixel right of x = 1 and the cylinder a disc, at the
// pixels the plot's linear map gives.
TEST(Dashboard, ObstacleSectionsAreShadedWhereTheGeometryIs) {
  model::Model m;
  geometry::Wall w;
  w.point = {1, 0, 0};
  w.normal = -math::Vec3::UnitX();
  geometry::Cylinder c;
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

// A run of 10 s along the x axis from 0 to 2 m at 0.2 m/s, sampled at 10 Hz, in cruise.
RunRecord straight_run() {
  RunRecord run;
  run.name = "straight";
  run.trajectory.names = {"t_s", "x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad", "u_m_s"};
  run.trajectory.columns.assign(run.trajectory.names.size(), {});
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    const double row[] = {t, 0.2 * t, 0, -1, 0, 0, 0, 0.2};
    for (size_t k = 0; k < run.trajectory.names.size(); ++k)
      run.trajectory.columns[k].push_back(row[k]);
  }
  run.summary = {{"outcome", "ok"}};
  return run;
}

// The pixel columns of the top view (the dashboard's upper left cell) that show the cruise
// colour of the path.
int path_columns(const Image& img, const DashboardOptions& o) {
  const int top = static_cast<int>(std::max(30.0, o.height * 0.05));
  const int cell_w = o.width / 3, cell_h = (o.height - top) / 3;
  int n = 0;
  for (int x = 0; x < cell_w; ++x) {
    for (int y = top; y < top + cell_h; ++y) {
      const Rgba p = img.at(x, y);
      if (p.b > 220 && p.g > 170 && p.r < 140) {
        ++n;
        break;
      }
    }
  }
  return n;
}

// A frame draws the path up to its own time: halfway through a straight run the top view's
// path is half as long as at the end, whichever frames were drawn before it.
TEST(Dashboard, AFrameDrawsThePathUpToItsTime) {
  const RunRecord run = straight_run();
  const DashboardOptions o{900, 600};
  const DashboardAnimator animator(run, o);
  const int whole = path_columns(animator.frame(10), o);
  const int half = path_columns(animator.frame(5), o);
  const int start = path_columns(animator.frame(0), o);
  ASSERT_GT(whole, 60);  // the path spans many pixels
  EXPECT_NEAR(static_cast<double>(half - start) / (whole - start), 0.5, 0.05)
      << half << " of " << whole;
  EXPECT_LE(start, 6);  // a dot, the start of the line
  // Drawing later frames first changes nothing.
  const Image again = animator.frame(5);
  const Image fresh = DashboardAnimator(run, o).frame(5);
  ASSERT_EQ(again.width(), fresh.width());
  int differ = 0;
  for (int y = 0; y < again.height(); ++y) {
    for (int x = 0; x < again.width(); ++x) differ += again.at(x, y).r != fresh.at(x, y).r;
  }
  EXPECT_EQ(differ, 0);
}

}  // namespace
}  // namespace snookie::render
