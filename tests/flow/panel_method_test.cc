#include "flow/panel_method.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flow/sphere_wall.h"

namespace snookie::flow {
namespace {

using math::Vec3;

// The largest error of the tangential surface velocity against `exact` at the centroids.
template <typename Exact>
double tangential_error(const PanelSolution& s, Exact exact) {
  double worst = 0;
  for (size_t i = 0; i < s.panels().size(); ++i) {
    const Vec3 u = s.panels()[i].centroid.normalized();
    const Vec3 d = s.surface_velocity(static_cast<int>(i)) - exact(u);
    worst = std::max(worst, (d - d.dot(u) * u).norm());
  }
  return worst;
}

// A free sphere moving with V along x: the surface velocity is the dipole's, whose tangential
// part is -(1/2) V sin(t) along the meridian (a slip of (3/2) V sin(t) relative to the body);
// C_m = 1/2. First order in the panels' size.
TEST(PanelMethod, FreeSphereConvergesToTheDipole) {
  const auto dipole = [](const Vec3& u) { return Vec3(1.5 * u.x() * u - Vec3::UnitX() / 2); };
  double last = 1;
  for (int rings : {9, 19}) {
    const PanelSolution s(body_of_revolution(sphere_profile(1, rings), 2 * rings), Vec3::UnitX(),
                          std::nullopt);
    EXPECT_LT(s.flux_residual(), 1e-12);
    for (const SourcePanel& p : s.panels()) ASSERT_GT(p.normal.dot(p.centroid), 0);  // outwards
    const double err = tangential_error(s, dipole);
    EXPECT_LT(err, last * 0.6) << rings;
    last = err;
    EXPECT_NEAR(s.added_mass() / (4 * M_PI / 3), 0.5, 0.05 * 9 / rings) << rings;
  }
  EXPECT_LT(last, 0.03);
}

// Near a wall, against the multipole solution (flow/sphere_wall.h), an independent method: the
// surface velocity and the wall's change of the added mass.
TEST(PanelMethod, SphereNearAWallAgreesWithTheMultipoleSolution) {
  const int rings = 19;
  const std::vector<SourcePanel> panels = body_of_revolution(sphere_profile(1, rings), 2 * rings);
  const double h = 1.25;
  const WallPlane wall{Vec3(-h, 0, 0), Vec3::UnitX()};  // the wall's normal is the local z
  for (WallMotion m : {WallMotion::kNormal, WallMotion::kParallel}) {
    const Vec3 V = m == WallMotion::kNormal ? Vec3::UnitX() : Vec3::UnitY();
    const SphereWallSolution exact = solve_sphere_wall(h, m);
    // World (x, y, z) is the solution's (z, x, y).
    const auto field = [&](const Vec3& u) {
      const Vec3 l = sphere_wall_velocity(exact, Vec3(u.y(), u.z(), u.x()));
      return Vec3(l.z(), l.x(), l.y());
    };
    const PanelSolution near(panels, V, wall), free(panels, V, std::nullopt);
    EXPECT_LT(tangential_error(near, field), 0.04);
    const double change = (near.added_mass() - free.added_mass()) / (4 * M_PI / 3);
    EXPECT_NEAR(change, sphere_wall_added_mass(exact) - 0.5,
                0.1 * (sphere_wall_added_mass(exact) - 0.5));
  }
}

// Lamb's prolate spheroid (semi-axes A = 2B): the added mass along its axis over its displaced
// mass, k1 = alpha0 / (2 - alpha0), alpha0 = (2 (1 - e^2)/e^3) (artanh(e) - e).
TEST(PanelMethod, ProlateSpheroidAgainstLamb) {
  const double A = 2, B = 1, e = std::sqrt(1 - B * B / (A * A));
  const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (std::atanh(e) - e);
  const double k1 = alpha0 / (2 - alpha0);
  const PanelSolution s(body_of_revolution(spheroid_profile(A, B, 31), 32), Vec3::UnitX(),
                        std::nullopt);
  EXPECT_NEAR(s.added_mass() / (4 * M_PI / 3 * A * B * B), k1, 0.03 * k1);
}

// In a corner of two walls at right angles, the images in each wall and the image of the image
// leave no flux through either wall.
TEST(PanelMethod, NoFluxThroughTheWallsOfACorner) {
  const std::vector<WallPlane> corner{{Vec3(-1.3, 0, 0), Vec3::UnitX()},
                                      {Vec3(0, -1.2, 0), Vec3::UnitY()}};
  const PanelSolution s(body_of_revolution(sphere_profile(1, 9), 18), Vec3(0.6, -0.8, 0.2), corner);
  EXPECT_LT(s.flux_residual(), 1e-12);
  for (double t : {-3.0, -0.5, 0.0, 0.7, 2.5}) {
    for (double zz : {-1.0, 0.4}) {
      EXPECT_LT(std::abs(s.velocity(Vec3(-1.3, t, zz)).x()), 1e-12);  // on the first wall
      EXPECT_LT(std::abs(s.velocity(Vec3(t, -1.2, zz)).y()), 1e-12);  // on the second
    }
  }
  EXPECT_THROW(
      PanelSolution(s.panels(), Vec3::UnitX(),
                    std::vector<WallPlane>{corner[0], {Vec3(0, -1.2, 0), Vec3(0.6, 0.8, 0)}}),
      std::invalid_argument);  // not at right angles
}

TEST(PanelMethod, CapsuleProfileAndBadInput) {
  const Profile p = capsule_profile(0.125, 0.74, 5, 4);
  EXPECT_DOUBLE_EQ(p.x.front(), 0.37);
  EXPECT_DOUBLE_EQ(p.x.back(), -0.37);
  EXPECT_EQ(p.radius.front(), 0);
  EXPECT_EQ(p.radius.back(), 0);
  for (double r : p.radius) EXPECT_LE(r, 0.125 + 1e-15);
  const std::vector<SourcePanel> panels = body_of_revolution(p, 8);
  EXPECT_THROW(PanelSolution(panels, Vec3::UnitX(), WallPlane{Vec3(0.3, 0, 0), Vec3::UnitX()}),
               std::invalid_argument);  // the wall cuts the body
  EXPECT_THROW(body_of_revolution(Profile{{0, 1}, {0, 0}}, 8), std::invalid_argument);
  EXPECT_THROW(body_of_revolution(Profile{{-1, 0, 1}, {0, 1, 0}}, 8),
               std::invalid_argument);  // tail first: the normals would point inwards
  // A capsule as short as its diameter is a sphere: no cylinder, a closed surface
  // (sum of n A = 0) of a sphere's added mass.
  const std::vector<SourcePanel> ball = body_of_revolution(capsule_profile(1, 2, 9, 4), 18);
  Vec3 closed = Vec3::Zero();
  for (const SourcePanel& q : ball) closed += q.area * q.normal;
  EXPECT_LT(closed.norm(), 1e-12);
  EXPECT_NEAR(PanelSolution(ball, Vec3::UnitX(), std::nullopt).added_mass() / (4 * M_PI / 3), 0.5,
              0.05);
}

}  // namespace
}  // namespace snookie::flow
