#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "flow/flow_model.h"
#include "flow/sphere_wall.h"
#include "flow/sphere_wall_table.h"
#include "tests/support/random_vectors.h"

namespace snookie::flow {
namespace {

using math::Vec3;
using test::random_unit;
using test::random_velocity;

constexpr double kA = 0.125;  // the nose radius [m]

// A plane through a random point with a random normal, and the nose at centre distance h·a.
struct Scene {
  TangentPlane plane;
  Nose nose;
};
Scene scene(std::mt19937& rng, double h) {
  Scene s;
  s.plane.obstacle = 0;
  s.plane.point = Vec3(0.3, -1.2, 0.7);
  s.plane.normal = random_unit(rng);
  const Vec3 t = random_unit(rng);
  s.nose.center =
      s.plane.point + h * kA * s.plane.normal + 0.4 * (t - t.dot(s.plane.normal) * s.plane.normal);
  s.nose.velocity = random_velocity(rng, 1.5);
  s.nose.radius = kA;
  return s;
}

// The exact velocity [m/s] at r from direct solves at h, composed by hand in the wall's frame:
// the independent reference for the model's frames, tables and sums.
Vec3 reference(const Scene& s, double h, const Vec3& r) {
  const Vec3 n = s.plane.normal, V = s.nose.velocity;
  const Vec3 along = V - V.dot(n) * n;
  // With no parallel part, any direction in the wall's plane.
  const bool oblique = along.norm() > 1e-12 * V.norm();
  const Vec3 ex = oblique ? along.normalized() : n.unitOrthogonal(), ey = n.cross(ex);
  const Vec3 d = (r - s.nose.center) / kA;
  const Vec3 p(d.dot(ex), d.dot(ey), d.dot(n));
  const Vec3 local = V.dot(n) * sphere_wall_velocity(solve_sphere_wall(h, WallMotion::kNormal), p) +
                     (oblique ? along.norm() : 0.0) *
                         sphere_wall_velocity(solve_sphere_wall(h, WallMotion::kParallel), p);
  return local.x() * ex + local.y() * ey + local.z() * n;
}

// Tabulated and untabulated (a solve per call), on the surface and off it, all round the nose
// (its poles on the wall's normal among the points), for an oblique velocity and one normal to
// the wall.
TEST(ExactSphereFlow, IsTheSphereWallSolutionInTheWorldFrame) {
  for (bool tabulated : {true, false}) {
    const ExactSphereFlow exact(tabulated);
    std::mt19937 rng(5);
    for (double h : {1.03, 1.4, 3.0}) {
      for (bool normal_motion : {false, true}) {
        Scene s = scene(rng, h);
        if (normal_motion) s.nose.velocity = -0.3 * s.plane.normal;
        const std::vector<TangentPlane> planes{s.plane};
        std::vector<Vec3> directions{s.plane.normal, -s.plane.normal};
        for (int i = 0; i < 30; ++i) directions.push_back(random_unit(rng));
        for (const Vec3& u : directions) {
          for (double radius : {kA, 1.3 * kA}) {  // on the surface (the table) and off it
            const Vec3 r = s.nose.center + radius * u;
            if ((r - s.plane.point).dot(s.plane.normal) <= 0) continue;
            const double tolerance = (!tabulated ? 1e-12
                                      : h < 1.05 ? 1e-4
                                                 : 1e-6) *
                                     s.nose.velocity.norm();
            EXPECT_LT((exact.velocity(s.nose, planes, r) - reference(s, h, r)).norm(), tolerance)
                << "h " << h << " radius " << radius << " tabulated " << tabulated << " normal "
                << normal_motion << " u " << u.transpose();
          }
        }
      }
    }
  }
}

// On the nose the exact flow has no flux through the sphere, (v - V)·r̂ = 0, to the table's
// accuracy; the mirror model's flux there is what it leaves out.
TEST(ExactSphereFlow, NoFluxThroughTheNoseWhereTheMirrorLeaks) {
  const ExactSphereFlow exact;
  const MirrorSphereFlow mirror;
  std::mt19937 rng(6);
  for (double h : {1.05, 1.5}) {
    const Scene s = scene(rng, h);
    const std::vector<TangentPlane> planes{s.plane};
    double exact_flux = 0, mirror_flux = 0;
    for (int i = 0; i < 200; ++i) {
      const Vec3 u = random_unit(rng), r = s.nose.center + kA * u;
      exact_flux = std::max(exact_flux,
                            std::abs((exact.velocity(s.nose, planes, r) - s.nose.velocity).dot(u)));
      mirror_flux = std::max(
          mirror_flux, std::abs((mirror.velocity(s.nose, planes, r) - s.nose.velocity).dot(u)));
    }
    const double V = s.nose.velocity.norm();
    EXPECT_LT(exact_flux, 1e-6 * V) << h;
    EXPECT_GT(mirror_flux, 0.02 * V) << h;  // the image dipole's radial flow at the nose
  }
}

// The batch path is velocity() row by row; far planes add nothing to the mirror model.
TEST(ExactSphereFlow, BatchesAndFarPlanes) {
  const ExactSphereFlow exact;
  const MirrorSphereFlow mirror;
  std::mt19937 rng(7);
  Scene s = scene(rng, 1.2);
  Scene far = scene(rng, SphereWallTable::kMaxH + 1);
  far.nose = s.nose;  // a second plane, farther than the table reaches
  far.plane.point = s.nose.center - (SphereWallTable::kMaxH + 1) * kA * far.plane.normal;
  const std::vector<TangentPlane> planes{s.plane, far.plane};
  PointBatch r, v;
  for (int i = 0; i < kBatch; ++i) r.row(i) = (s.nose.center + kA * random_unit(rng)).transpose();
  exact.velocities(s.nose, planes, r, v);
  for (int i = 0; i < kBatch; ++i) {
    const Vec3 ri = r.row(i).transpose();
    EXPECT_EQ(v.row(i).transpose(), exact.velocity(s.nose, planes, ri));
    const Vec3 only_near = exact.velocity(s.nose, {s.plane}, ri);
    const Vec3 mirror_far =
        mirror.velocity(s.nose, {far.plane}, ri) - mirror.velocity(s.nose, {}, ri);
    EXPECT_LT((exact.velocity(s.nose, planes, ri) - (only_near + mirror_far)).norm(), 1e-15);
  }
  EXPECT_EQ(make_flow_model("exact")->name(), "exact");
}

// Far from the wall the image flow at the nose is nearly uniform, and a sphere in a uniform
// stream U slips at (3/2) U sin(t) where the mirror model, which does not let the sphere answer
// its image, has U sin(t): the wall's change of the flow along the surface is 3/2 of the
// mirror's in the limit, to O(a/h).
TEST(ExactSphereFlow, FarFromTheWallTheSlipChangeIsThreeHalvesOfTheMirrors) {
  const ExactSphereFlow exact;
  const MirrorSphereFlow mirror;
  std::mt19937 rng(8);
  const Scene s = scene(rng, 40.0);
  const std::vector<TangentPlane> planes{s.plane};
  for (int i = 0; i < 20; ++i) {
    const Vec3 u = random_unit(rng), r = s.nose.center + kA * u;
    const Vec3 free = mirror.velocity(s.nose, {}, r);
    const Vec3 de = exact.velocity(s.nose, planes, r) - free;
    const Vec3 dm = mirror.velocity(s.nose, planes, r) - free;
    const Vec3 te = de - de.dot(u) * u, tm = dm - dm.dot(u) * u;  // along the surface
    if (tm.norm() < 0.3 * dm.norm()) continue;
    EXPECT_NEAR(te.norm() / tm.norm(), 1.5, 0.05);
  }
}

}  // namespace
}  // namespace snookie::flow
