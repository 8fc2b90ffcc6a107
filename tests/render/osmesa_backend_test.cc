#include <gtest/gtest.h>

#include <cmath>

#include "render/backend.h"

namespace snookie::render {
namespace {

enum class Hue { kOther, kRed, kGreen };
Hue hue(Rgba p) {
  if (p.r > p.g + 40 && p.r > p.b + 40) return Hue::kRed;
  if (p.g > p.r + 40 && p.g > p.b + 40) return Hue::kGreen;
  return Hue::kOther;
}

struct Blob {
  double n = 0, cx = 0, cy = 0;
};

Blob red_blob(const Image& img) {
  Blob b;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (hue(img.at(x, y)) != Hue::kRed) continue;
      b.n += 1;
      b.cx += x + 0.5;
      b.cy += y + 0.5;
    }
  }
  if (b.n > 0) {
    b.cx /= b.n;
    b.cy /= b.n;
  }
  return b;
}

// The same silhouette by casting a ray through every pixel centre at the analytic sphere: an
// independent computation of what the projection must show.
Blob ray_cast_sphere(const Camera& c, int w, int h, const math::Vec3& centre, double r) {
  const math::Vec3 f = (c.target - c.eye).normalized();
  const math::Vec3 s = f.cross(c.up).normalized(), u = s.cross(f);
  const double t = std::tan(math::deg_to_rad(c.fov_y_deg) / 2);
  Blob b;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double ndc_x = (x + 0.5) / w * 2 - 1, ndc_y = 1 - (y + 0.5) / h * 2;
      const math::Vec3 d = (f + s * ndc_x * t * w / h + u * ndc_y * t).normalized();
      const math::Vec3 oc = c.eye - centre;
      const double bb = oc.dot(d), cc = oc.squaredNorm() - r * r;
      if (bb * bb - cc < 0) continue;
      b.n += 1;
      b.cx += x + 0.5;
      b.cy += y + 0.5;
    }
  }
  b.cx /= b.n;
  b.cy /= b.n;
  return b;
}

class OsmesaBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    backend_ = make_backend();
    if (!backend_->available()) GTEST_SKIP() << "built without OSMesa";
  }
  std::unique_ptr<Backend> backend_;
};

TEST_F(OsmesaBackendTest, RedSphereBeforeGreenWallMatchesTheProjection) {
  Camera cam;
  cam.eye = math::Vec3::Zero();
  cam.target = math::Vec3::UnitX();
  cam.up = math::Vec3::UnitZ();
  cam.fov_y_deg = 40;
  const int w = 640, h = 480;
  const math::Vec3 centre(4, 0.6, -0.3);
  const double r = 0.5;
  Scene scene;
  scene.fog = false;
  add_sphere(scene, centre, r, {230, 20, 20, 255}, 96);
  add_plane_patch(scene, {6, 0, 0}, -math::Vec3::UnitX(), 5, {20, 200, 20, 255});
  const Image img = backend_->draw(scene, cam, {w, h, 4});
  ASSERT_EQ(img.width(), w);
  ASSERT_EQ(img.height(), h);

  const Blob got = red_blob(img);
  const Blob want = ray_cast_sphere(cam, w, h, centre, r);
  ASSERT_GT(got.n, 1000);
  EXPECT_NEAR(got.cx, want.cx, 1.0);
  EXPECT_NEAR(got.cy, want.cy, 1.0);
  // Equivalent radii sqrt(area/π) within a pixel.
  EXPECT_NEAR(std::sqrt(got.n / M_PI), std::sqrt(want.n / M_PI), 1.0);
  // The projected centre of the sphere is red (it is in front), the corners show the wall.
  const Vec2 p = cam.project(centre, w, h);
  EXPECT_EQ(hue(img.at(static_cast<int>(p.x), static_cast<int>(p.y))), Hue::kRed);
  EXPECT_EQ(hue(img.at(5, 5)), Hue::kGreen);
  EXPECT_EQ(hue(img.at(w - 5, h - 5)), Hue::kGreen);
}

TEST_F(OsmesaBackendTest, SphereBehindTheWallIsHidden) {
  Camera cam;
  cam.eye = math::Vec3::Zero();
  cam.target = math::Vec3::UnitX();
  Scene scene;
  scene.fog = false;
  add_sphere(scene, {8, 0, 0}, 0.5, {230, 20, 20, 255});
  add_plane_patch(scene, {6, 0, 0}, -math::Vec3::UnitX(), 5, {20, 200, 20, 255});
  const Image img = backend_->draw(scene, cam, {320, 240, 4});
  EXPECT_EQ(red_blob(img).n, 0);
  EXPECT_EQ(hue(img.at(160, 120)), Hue::kGreen);
}

TEST_F(OsmesaBackendTest, TopViewOfAStraightTrajectoryIsAStraightLineWhereProjected) {
  // A line from (0, 0) to (4, 2) at z = 0, seen from above; every column of the image between
  // the ends has its ink centred on the projected line within a pixel.
  Bounds b;
  b.add({-0.5, -0.5, -0.1});
  b.add({4.5, 2.5, 0.1});
  const int w = 800, h = 500;
  const Camera cam = top_camera(b, static_cast<double>(w) / h);
  Scene scene;
  scene.fog = false;
  scene.line_width_px = 3;
  const math::Vec3 a(0, 0, 0), e(4, 2, 0);
  for (int i = 0; i < 50; ++i) {  // recorded as many short segments, as a trajectory is
    add_line(scene, a + (e - a) * i / 50.0, a + (e - a) * (i + 1) / 50.0, {255, 40, 40, 255});
  }
  const Image img = backend_->draw(scene, cam, {w, h, 4});
  const Vec2 pa = cam.project(a, w, h), pe = cam.project(e, w, h);
  int checked = 0;
  for (int x = static_cast<int>(pa.x) + 3; x < static_cast<int>(pe.x) - 3; ++x) {
    double sum = 0, weight = 0;
    for (int y = 0; y < h; ++y) {
      if (hue(img.at(x, y)) != Hue::kRed) continue;
      sum += y + 0.5;
      weight += 1;
    }
    ASSERT_GT(weight, 0) << "column " << x;
    const double expected = pa.y + (pe.y - pa.y) * (x + 0.5 - pa.x) / (pe.x - pa.x);
    EXPECT_NEAR(sum / weight, expected, 1.0) << "column " << x;
    EXPECT_LE(weight, 6) << "column " << x;  // a 3-px line across a 27° slope
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

bool same_pixels(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (!(a.at(x, y) == b.at(x, y))) return false;
    }
  }
  return true;
}

TEST_F(OsmesaBackendTest, ClosedSurfacesHideTheirInsideAndOpenOnesShowBothSides) {
  const ViewOptions o{320, 240, 4};
  // From outside, a green sphere inside a red one does not show.
  Camera outside;
  outside.eye = {5, 0, 0};
  Scene nested;
  nested.fog = false;
  add_sphere(nested, math::Vec3::Zero(), 1.0, {230, 20, 20, 255}, 32);
  add_sphere(nested, math::Vec3::Zero(), 0.3, {20, 200, 20, 255}, 16);
  const Image a = backend_->draw(nested, outside, o);
  EXPECT_EQ(hue(a.at(160, 120)), Hue::kRed);
  int green = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) green += hue(a.at(x, y)) == Hue::kGreen;
  }
  EXPECT_EQ(green, 0);
  // From inside a closed sphere its back faces are culled: an open plane beyond it shows, also
  // from its back (its normal points away from the camera), and the corners show the water.
  Camera inside;
  inside.eye = math::Vec3::Zero();
  inside.target = math::Vec3::UnitX();
  Scene room;
  room.fog = false;
  add_sphere(room, math::Vec3::Zero(), 3.0, {230, 20, 20, 255}, 32);
  add_plane_patch(room, {2, 0, 0}, math::Vec3::UnitX(), 0.5, {20, 200, 20, 255});
  const Image b = backend_->draw(room, inside, o);
  EXPECT_EQ(hue(b.at(160, 120)), Hue::kGreen);
  EXPECT_EQ(b.at(3, 3), room.background);
  EXPECT_EQ(b.at(316, 236), room.background);
}

TEST_F(OsmesaBackendTest, AFrozenSceneWithMovingPartsDrawsLikeTheWholeScene) {
  Camera cam;
  cam.eye = {3, -2, 1.5};
  const ViewOptions o{320, 240, 4};
  auto fixed = [](double radius) {
    Scene s;
    add_sphere(s, math::Vec3::Zero(), radius, {200, 60, 40, 255}, 32);
    add_plane_patch(s, {0, 0, -0.9}, math::Vec3::UnitZ(), 3, {40, 160, 60, 255});
    add_line(s, {-2, 2, -0.85}, {2, 2, -0.85}, {255, 255, 0, 255});
    return s;
  };
  auto add_moving = [](Scene& s) {
    add_box(s, {0.5, -1.3, 0.2}, math::Quat::Identity(), math::Vec3::Constant(0.2),
            {40, 40, 220, 255});
    add_line(s, {-2, -2, -0.85}, {-2, 2, -0.85}, {255, 0, 255, 255});
  };
  Scene whole = fixed(0.8), other_whole = fixed(0.5);
  add_moving(whole);
  add_moving(other_whole);
  const Image want = backend_->draw(whole, cam, o),
              other_want = backend_->draw(other_whole, cam, o);
  ASSERT_FALSE(same_pixels(want, other_want));

  // Copies of frozen scenes, as a video makes them; a second frozen scene in between must not
  // disturb the first one's kept geometry.
  const Scene frozen = freeze(fixed(0.8)), other = freeze(fixed(0.5));
  for (int pass = 0; pass < 2; ++pass) {
    Scene frame = frozen, other_frame = other;
    add_moving(frame);
    add_moving(other_frame);
    EXPECT_TRUE(same_pixels(backend_->draw(frame, cam, o), want)) << "pass " << pass;
    EXPECT_TRUE(same_pixels(backend_->draw(other_frame, cam, o), other_want)) << "pass " << pass;
  }
  // Every pixel is opaque.
  for (int y = 0; y < want.height(); ++y) {
    for (int x = 0; x < want.width(); ++x) ASSERT_EQ(want.at(x, y).a, 255);
  }
}

}  // namespace
}  // namespace snookie::render
