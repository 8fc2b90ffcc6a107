#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snookie::render {
namespace {

// A pinhole camera at the origin looking along +x: a point at depth d, offset (h, v) to the
// left and up, lands at f·(−h, −v)/d pixels from the centre, f = (H/2)/tan(fov/2).
TEST(Camera, PerspectiveProjectionIsThePinholeModel) {
  Camera c;
  c.eye = math::Vec3::Zero();
  c.target = math::Vec3::UnitX();
  c.up = math::Vec3::UnitZ();
  c.fov_y_deg = 50;
  const int w = 1000, h = 600;
  const double f = (h / 2.0) / std::tan(math::deg_to_rad(50) / 2);
  for (const math::Vec3& p :
       {math::Vec3(2, 0, 0), math::Vec3(3, 0.4, -0.2), math::Vec3(5, -1, 1.5)}) {
    double depth = 0;
    const Vec2 px = c.project(p, w, h, &depth);
    EXPECT_NEAR(depth, p.x(), 1e-12);
    EXPECT_NEAR(px.x, w / 2.0 - f * p.y() / p.x(), 1e-9);
    EXPECT_NEAR(px.y, h / 2.0 - f * p.z() / p.x(), 1e-9);
  }
}

TEST(Camera, TopViewMapsMetresLinearlyWithXRightAndYUp) {
  Bounds b;
  b.add({-1, -0.5, -0.2});
  b.add({3, 1.5, 0.2});
  const int w = 800, h = 600;
  const Camera c = top_camera(b, static_cast<double>(w) / h);
  const Vec2 o = c.project({0, 0, 0}, w, h), ex = c.project({1, 0, 0}, w, h),
             ey = c.project({0, 1, 0}, w, h), ez = c.project({0, 0, 1}, w, h);
  const double scale = h / (2 * c.half_height);  // pixels per metre
  EXPECT_NEAR(ex.x - o.x, scale, 1e-9);
  EXPECT_NEAR(ex.y - o.y, 0, 1e-9);
  EXPECT_NEAR(ey.y - o.y, -scale, 1e-9);  // y up is image up
  EXPECT_NEAR(ez.x - o.x, 0, 1e-9);       // height does not move a point in the top view
  EXPECT_NEAR(ez.y - o.y, 0, 1e-9);
  // The bounds are inside the image.
  for (const math::Vec3& p : {b.lo, b.hi}) {
    const Vec2 q = c.project(p, w, h);
    EXPECT_GT(q.x, 0);
    EXPECT_LT(q.x, w);
    EXPECT_GT(q.y, 0);
    EXPECT_LT(q.y, h);
  }
}

TEST(Camera, SideViewShowsXRightAndZUp) {
  Bounds b;
  b.add({0, 0, -1});
  b.add({2, 1, 0});
  const Camera c = side_camera(b, 2.0);
  const Vec2 o = c.project({0, 0, 0}, 400, 200), ex = c.project({1, 0, 0}, 400, 200),
             ez = c.project({0, 0, 1}, 400, 200), ey = c.project({0, 1, 0}, 400, 200);
  EXPECT_GT(ex.x, o.x);
  EXPECT_LT(ez.y, o.y);
  EXPECT_NEAR(ey.x, o.x, 1e-9);
  EXPECT_NEAR(ey.y, o.y, 1e-9);
}

// The perspective view looks at the centre from the requested direction and keeps every corner
// of the bounds in the image.
TEST(Camera, PerspectiveViewFromAzimuthAndElevationHoldsTheBounds) {
  Bounds b;
  b.add({-1, -0.5, -2.5});
  b.add({3, 1.5, -1.5});
  for (const auto& [az, el] :
       {std::pair{-130.0, 31.0}, std::pair{0.0, 10.0}, std::pair{90.0, 60.0}}) {
    const Camera c = perspective_camera(b, 16.0 / 9.0, az, el);
    const math::Vec3 dir = (c.eye - c.target).normalized();
    EXPECT_NEAR((c.target - b.centre()).norm(), 0, 1e-12);
    EXPECT_NEAR(dir.z(), std::sin(math::deg_to_rad(el)), 1e-12);
    EXPECT_NEAR(std::atan2(dir.y(), dir.x()), math::deg_to_rad(az), 1e-12);
    for (int k = 0; k < 8; ++k) {
      const math::Vec3 p((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(),
                         (k & 4) ? b.hi.z() : b.lo.z());
      double depth = 0;
      const Vec2 q = c.project(p, 1280, 720, &depth);
      EXPECT_GT(depth, 0);
      EXPECT_GT(q.x, 0);
      EXPECT_LT(q.x, 1280);
      EXPECT_GT(q.y, 0);
      EXPECT_LT(q.y, 720);
    }
  }
}

}  // namespace
}  // namespace snookie::render
