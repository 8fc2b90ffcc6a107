#include "hydro/hull_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hydro/kirchhoff.h"

namespace snookie::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// A diagonal virtual mass (G at the hull centre), with the numbers of Snookie's scale: mass
// 36 kg, added mass 3 kg in surge and 19 kg across, inertia 0.23 / 1.5 kg m², added inertia
// 0 / 0.5 kg m².
struct Fixture {
  math::Mat6 mu = (math::Vec6() << 39, 55, 55, 0.23, 2.0, 2.0).finished().asDiagonal();
  math::Mat6 mu_inv = mu.inverse();
  DragParams drag{0.3, 0.3, kPi * 0.125 * 0.125, kPi * 0.125 * 0.125 + 2 * 0.125 * 0.49};
  math::Vec3 r_GB = math::Vec3::Zero();
  HullPlant plant(double weight = 0, double buoyancy = 0, bool with_drag = true) const {
    static const DragParams none{0, 0, 0, 0};
    return {mu, mu_inv, with_drag ? drag : none, r_GB, 1000, weight, buoyancy};
  }
};

HullState advance(const HullPlant& p, HullState x, const math::Vec6& tau, double dt, int steps) {
  for (int k = 0; k < steps; ++k)
    x = rk4_step(p, x, tau, hull_acceleration(p, x.q_WB, x.nu, tau), dt);
  return x;
}

// The wrench is drag at the hull centre plus the restoring wrench: with the centre 2 cm above G
// and a side velocity, the drag's moment about G is r × F, and neutral buoyancy leaves only the
// righting couple of a tilted hull.
TEST(HullMotion, WrenchIsDragAtTheCentrePlusRestoring) {
  Fixture f;
  f.r_GB = math::Vec3(0, 0, 0.02);
  const HullPlant p = f.plant(350, 350);
  math::Vec6 nu;
  nu << 0.5, 0.2, 0, 0, 0, 0;
  const math::Quat q(Eigen::AngleAxisd(0.3, math::Vec3::UnitX()));
  const HullWrench w = hull_wrench(p, q, nu);
  const math::Vec3 f_drag = drag_force(nu.head<3>(), 1000, f.drag);
  EXPECT_NEAR((w.drag.head<3>() - f_drag).norm(), 0, 1e-12);
  EXPECT_NEAR((w.drag.tail<3>() - f.r_GB.cross(f_drag)).norm(), 0, 1e-12);
  EXPECT_NEAR(w.restoring.head<3>().norm(), 0, 1e-12);
  // Roll by +0.3 rad: buoyancy 350 N at 2 cm above G gives the couple -350·0.02·sin 0.3 about x.
  EXPECT_NEAR(w.restoring(3), -350 * 0.02 * std::sin(0.3), 1e-12);
}

// A spin about the symmetry axis is steady in an ideal fluid (Ω × μΩ = 0): after any number of
// steps the orientation is the rotation by ω t about x, on the unit sphere, to RK4's truncation
// of exp(ω dt/2): about (ω dt/2)⁵/5! per step, 8e-13 at 10 ms, 8e-10 over 1000 steps (measured
// 6.2e-10).
TEST(HullMotion, SteadySpinTurnsByOmegaT) {
  const Fixture f;
  const HullPlant p = f.plant(0, 0, false);
  HullState x;
  x.nu << 0, 0, 0, 2.0, 0, 0;
  x = advance(p, x, math::Vec6::Zero(), 0.01, 1000);  // 10 s at 10 ms
  const math::Quat expected(Eigen::AngleAxisd(20.0, math::Vec3::UnitX()));
  EXPECT_NEAR(x.q_WB.angularDistance(expected), 0, 1.6e-9);
  EXPECT_NEAR(x.q_WB.norm(), 1, 1e-15);
  EXPECT_NEAR(x.nu(3), 2.0, 1e-15);
}

// Coasting in surge with quadratic drag, μ11 u̇ = -k u², has u(t) = u0 / (1 + t/τ),
// τ = μ11 / (k u0), x(t) = (μ11/k) ln(1 + t/τ). One step's error is O(dt⁵): halving dt divides
// it by 2⁵ = 32.
TEST(HullMotion, OneStepErrorIsFifthOrder) {
  const Fixture f;
  const HullPlant p = f.plant();
  const double k = 0.5 * 1000 * f.drag.c_forward * f.drag.area_forward, u0 = 1.5;
  const double tau = f.mu(0, 0) / (k * u0);
  auto error = [&](double dt) {
    HullState x;
    x.nu << u0, 0, 0, 0, 0, 0;
    const HullState y = advance(p, x, math::Vec6::Zero(), dt, 1);
    return std::abs(y.p_WB.x() - f.mu(0, 0) / k * std::log1p(dt / tau)) +
           std::abs(y.nu(0) - u0 / (1 + dt / tau));
  };
  const double e1 = error(0.2), e2 = error(0.1);
  EXPECT_GT(e1, 1e-10);  // far above rounding
  EXPECT_NEAR(e1 / e2, 32, 3);
  RecordProperty("ratio", std::to_string(e1 / e2));
}

}  // namespace
}  // namespace snookie::hydro
