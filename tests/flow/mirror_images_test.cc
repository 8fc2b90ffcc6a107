#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "flow/dipole.h"
#include "flow/flow_model.h"
#include "tests/support/random_vectors.h"

namespace snookie::flow {
namespace {

using math::Vec3;

constexpr double kA = 0.125;       // Snookie's nose radius a [m] (§IV)
constexpr double kMaxSpeed = 1.5;  // of the random velocities [m/s]
using test::random_unit;
using test::random_velocity;

// The dipole of §IV written out here: v(r, V) = a³/(2|r|⁵) [3(V·r) r - |r|² V].
Vec3 paper_dipole(const Vec3& r, const Vec3& V) {
  const double rn = r.norm();
  return std::pow(kA, 3) / (2 * std::pow(rn, 5)) * (3 * V.dot(r) * r - rn * rn * V);
}

// A random plane, and a nose at `gap` [m] (surface to plane) on its water side.
struct Scene {
  TangentPlane plane;
  Nose nose;
};
Scene random_scene(std::mt19937& rng, double gap) {
  Scene s;
  std::uniform_real_distribution<double> coord(-2, 2);
  s.plane.obstacle = 0;
  s.plane.point = Vec3(coord(rng), coord(rng), coord(rng));
  s.plane.normal = random_unit(rng);
  const Vec3 t = random_unit(rng);
  const Vec3 along = (t - t.dot(s.plane.normal) * s.plane.normal);  // lateral offset of N
  s.nose.center = s.plane.point + (kA + gap) * s.plane.normal + 0.5 * along;
  s.nose.velocity = random_velocity(rng, kMaxSpeed);  // oblique to the plane in general
  s.nose.radius = kA;
  return s;
}

// Two unit vectors spanning the plane with normal n.
void plane_axes(const Vec3& n, Vec3& e1, Vec3& e2) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  e1 = (t - t.dot(n) * n).normalized();
  e2 = n.cross(e1);
}

TEST(MirrorImages, NoFlowThroughTheWall) {
  const MirrorSphereFlow flow;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> gap(0.005, 0.5), lateral(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Scene s = random_scene(rng, gap(rng));
    Vec3 e1, e2;
    plane_axes(s.plane.normal, e1, e2);
    // Foot of the perpendicular from N: where the field on the wall is strongest.
    const Vec3 foot =
        s.nose.center - s.plane.normal.dot(s.nose.center - s.plane.point) * s.plane.normal;
    for (int k = 0; k < 20; ++k) {
      const Vec3 x = foot + lateral(rng) * e1 + lateral(rng) * e2;
      const Vec3 v = flow.velocity(s.nose, {s.plane}, x);
      const Vec3 bare = dipole_velocity(x - s.nose.center, s.nose.velocity, kA);
      // The mirror image cancels the wall-normal part exactly; what remains is rounding of
      // terms the size of the bare field: 1e-13 of |bare|.
      EXPECT_NEAR(v.dot(s.plane.normal), 0, 1e-13 * bare.norm());
      // The test has teeth: the bare dipole alone does cross the wall.
      if (k == 0) {
        EXPECT_GT(std::abs(bare.dot(s.plane.normal)), 1e-6 * bare.norm());
      }
    }
  }
}

// eq (6) written out: v = v(r, V) + v(2D + r, V'), r relative to N, D from the wall to N,
// V' = V - 2D(D·V)/|D|².
TEST(MirrorImages, OnePlaneIsEquationSix) {
  const MirrorSphereFlow flow;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> gap(0.005, 0.5);
  for (int i = 0; i < 200; ++i) {
    const Scene s = random_scene(rng, gap(rng));
    const Vec3 D = (s.nose.center - s.plane.point).dot(s.plane.normal) * s.plane.normal;
    const Vec3 V = s.nose.velocity;
    const Vec3 Vm = V - 2 * D * D.dot(V) / D.squaredNorm();
    const Vec3 r = kA * random_unit(rng);  // a sensor point on the nose, relative to N
    const Vec3 expected = paper_dipole(r, V) + paper_dipole(2 * D + r, Vm);
    // Two evaluations of the same closed form in a different order: 1e-13 of |V|.
    EXPECT_NEAR((flow.velocity(s.nose, {s.plane}, s.nose.center + r) - expected).norm(), 0,
                1e-13 * V.norm());
  }
}

TEST(MirrorImages, ImagesAddLinearly) {
  const MirrorSphereFlow flow;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> gap(0.01, 0.5);
  for (int i = 0; i < 100; ++i) {
    Scene s = random_scene(rng, gap(rng));
    // A second plane, also on the far side of the nose from the fluid around it.
    TangentPlane second;
    second.obstacle = 1;
    second.normal = random_unit(rng);
    second.point = s.nose.center - (kA + gap(rng)) * second.normal;
    const Vec3 x = s.nose.center + kA * random_unit(rng);
    const Vec3 bare = flow.velocity(s.nose, {}, x);
    const Vec3 one = flow.velocity(s.nose, {s.plane}, x) - bare;
    const Vec3 two = flow.velocity(s.nose, {second}, x) - bare;
    const Vec3 both = flow.velocity(s.nose, {s.plane, second}, x) - bare;
    // Superposition of potential flows (eq 6 per plane): rounding of O(|V|) terms only.
    EXPECT_NEAR((both - (one + two)).norm(), 0, 1e-13 * s.nose.velocity.norm());
    EXPECT_EQ(bare, dipole_velocity(x - s.nose.center, s.nose.velocity, kA));
  }
}

TEST(MirrorImages, FarWallTendsToTheBareDipole) {
  const MirrorSphereFlow flow;
  std::mt19937 rng(14);
  for (double gap : {0.1, 1.0, 10.0, 100.0}) {
    double worst_ratio = 0;
    for (int i = 0; i < 50; ++i) {
      const Scene s = random_scene(rng, gap);
      const Vec3 x = s.nose.center + kA * random_unit(rng);
      const Vec3 diff = flow.velocity(s.nose, {s.plane}, x) -
                        dipole_velocity(x - s.nose.center, s.nose.velocity, kA);
      // |v_dipole(r)| ≤ a³|V|/|r|³ (its maximum, along V), and the mirror centre is at least
      // 2|D| - a = 2(a + gap) - a from any point of the nose: a closed-form bound.
      const double bound =
          std::pow(kA, 3) * s.nose.velocity.norm() / std::pow(2 * (kA + gap) - kA, 3);
      EXPECT_LE(diff.norm(), bound * (1 + 1e-12)) << "gap = " << gap;
      worst_ratio = std::max(worst_ratio, diff.norm() / s.nose.velocity.norm());
    }
    // At 100 m the image is below 1e-9 of |V|: (0.125 / 200)³ = 2.4e-10.
    if (gap == 100.0) {
      EXPECT_LT(worst_ratio, 1e-9);
    }
  }
}

// Gliding parallel to a wall the mirror sphere moves with V' = V; approaching head-on it
// moves with V' = -V (the wall-normal component flips).
TEST(MirrorImages, MirrorVelocityReflectsTheNormalComponent) {
  const MirrorSphereFlow flow;
  TangentPlane wall;
  wall.point = Vec3(0, 0.3, 0);
  wall.normal = Vec3(0, -1, 0);
  Nose nose;
  nose.velocity = Vec3(0.1, 0, 0);
  // The wall-side sensor at (0, a, 0) sits across the motion from both N and the image centre
  // (0, 0.6, 0); with V' = V along x each dipole gives -a³V/(2|r|³) there.
  const Vec3 sensor(0, kA, 0);
  const Vec3 v = flow.velocity(nose, {wall}, sensor);
  const double d_image = 0.6 - kA;
  const Vec3 expected = -0.5 * nose.velocity - 0.5 * std::pow(kA / d_image, 3) * nose.velocity;
  EXPECT_NEAR((v - expected).norm(), 0, 1e-15);  // closed form; rounding only
  // Head-on: V = (0, 0.1, 0) towards the wall; at the sensor both fields are along y.
  nose.velocity = Vec3(0, 0.1, 0);
  const Vec3 v2 = flow.velocity(nose, {wall}, sensor);
  // Bare: a³/(2a⁵)(3·0.1·a·a - a²·0.1) ŷ = 0.1 ŷ; image at r = (0, a - 0.6, 0) with V' = -V:
  // a³/(2|r|⁵)(3(V'·r) r - |r|² V') = a³/|r|³ V' = -(a/d)³ V.
  const Vec3 expected2 = nose.velocity - std::pow(kA / d_image, 3) * nose.velocity;
  EXPECT_NEAR((v2 - expected2).norm(), 0, 1e-15);  // closed form; rounding only
}

// velocities(), the sensor stage's batch, is velocity() at every row for any number of planes:
// the images are the same, placed once. Rounding only (1e-15 of |V|).
TEST(MirrorImages, BatchIsVelocityAtEveryPoint) {
  const MirrorSphereFlow flow;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> gap(0.005, 0.5);
  for (int i = 0; i < 100; ++i) {
    const Scene s = random_scene(rng, gap(rng));
    std::vector<TangentPlane> planes;
    for (int k = 0; k < i % 4; ++k) {  // 0 to 3 planes
      TangentPlane p;
      p.obstacle = k;
      p.normal = random_unit(rng);
      p.point = s.nose.center - (kA + gap(rng)) * p.normal;
      planes.push_back(p);
    }
    PointBatch r, v;
    for (int k = 0; k < kBatch; ++k) r.row(k) = (s.nose.center + kA * random_unit(rng)).transpose();
    flow.velocities(s.nose, planes, r, v);
    for (int k = 0; k < kBatch; ++k) {
      const Vec3 expected = flow.velocity(s.nose, planes, r.row(k).transpose());
      EXPECT_NEAR((v.row(k).transpose() - expected).norm(), 0, 1e-15 * s.nose.velocity.norm())
          << i << " row " << k;
    }
  }
}

// A flow model that only defines velocity() gets its batch from it, row by row.
TEST(MirrorImages, DefaultBatchAsksVelocityAtEveryPoint) {
  struct Uniform final : FlowModel {  // v = (1 + number of planes) · r: easy to check
    std::string name() const override { return "uniform"; }
    Vec3 velocity(const Nose&, const std::vector<TangentPlane>& planes,
                  const Vec3& r) const override {
      return (1.0 + static_cast<double>(planes.size())) * r;
    }
  };
  const Uniform flow;
  PointBatch r, v;
  for (int k = 0; k < kBatch; ++k) r.row(k) << k, -k, 2 * k;
  flow.velocities(Nose{}, {TangentPlane{}, TangentPlane{}}, r, v);
  EXPECT_EQ(v, 3 * r);
}

}  // namespace
}  // namespace snookie::flow
