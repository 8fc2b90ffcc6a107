#include "hydro/capsule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snookie::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// Snookie (§II, §V-A): radius a = 12.5 cm, overall length L = 74 cm, water ρ = 1000 kg/m³.
constexpr double kA = 0.125;
constexpr double kL = 0.74;
constexpr double kRho = 1000;

TEST(Capsule, VolumeGivesThePapersMass) {
  // §V-A: m ≈ ρπ[4a³/3 + a²(L - 2a)] "= 32 kg".
  const double m_paper_formula = kRho * kPi * (4 * kA * kA * kA / 3 + kA * kA * (kL - 2 * kA));
  EXPECT_NEAR(kRho * capsule_volume(kA, kL), m_paper_formula, 1e-12);  // same formula, rounding
  EXPECT_NEAR(kRho * capsule_volume(kA, kL), 32.0, 0.5);     // the paper prints whole kilograms
  EXPECT_NEAR(kRho * capsule_volume(kA, kL), 32.23, 0.005);  // 32.234 by hand
}

TEST(Capsule, VolumeLimits) {
  // L = 2a: a sphere, 4/3 π a³. Every extra metre of length adds a cylinder slice of πa².
  EXPECT_NEAR(capsule_volume(0.3, 0.6), 4.0 / 3.0 * kPi * 0.027, 1e-15);
  EXPECT_NEAR(capsule_volume(0.3, 1.6) - capsule_volume(0.3, 0.6), kPi * 0.09 * 1.0, 1e-14);
}

// Mass properties of a uniform capsule by a 3-D midpoint lattice over the bounding box. The
// capsule is taken by its definition (points within a of the axis segment |x| <= L/2 - a), not
// by its decomposition into a cylinder and two hemispheres. Mirror symmetry about the three
// coordinate planes lets us sum over one octant.
struct Lattice {
  double volume = 0;
  double ixx_per_mass = 0;  // (1/V) ∫ (y² + z²) dV
  double iyy_per_mass = 0;  // (1/V) ∫ (x² + z²) dV
  double izz_per_mass = 0;  // (1/V) ∫ (x² + y²) dV
};

Lattice integrate_capsule(double a, double length, int cells_per_radius) {
  const double h = a / cells_per_radius;
  const double half_segment = length / 2 - a;
  const int nx = static_cast<int>(std::ceil((length / 2) / h));
  double count = 0, sxx = 0, syy = 0, szz = 0;
  for (int i = 0; i < nx; ++i) {
    const double x = (i + 0.5) * h;
    const double dx = std::max(x - half_segment, 0.0);  // distance along x beyond the segment
    for (int j = 0; j < cells_per_radius; ++j) {
      const double y = (j + 0.5) * h;
      for (int k = 0; k < cells_per_radius; ++k) {
        const double z = (k + 0.5) * h;
        if (dx * dx + y * y + z * z > a * a) continue;
        count += 1;
        sxx += y * y + z * z;
        syy += x * x + z * z;
        szz += x * x + y * y;
      }
    }
  }
  return {8 * count * h * h * h, sxx / count, syy / count, szz / count};
}

void expect_inertia_matches_lattice(double a, double length) {
  // Spacing a/200: the lattice's boundary error, measured while writing this test, is
  // ≤ 1.2e-4 relative for these shapes and shrinks on refinement; 5e-4 allows for it. (Dropping
  // the 3ah/8 parallel-axis term, for instance, would be a 14 % error for Snookie.)
  const Lattice num = integrate_capsule(a, length, 200);
  const double rel = 5e-4;
  const double mass = 2.5;  // any mass: the inertia is linear in it
  const math::Mat3 inertia = capsule_inertia(a, length, mass);
  EXPECT_NEAR(num.volume, capsule_volume(a, length), rel * capsule_volume(a, length));
  EXPECT_NEAR(inertia(0, 0), mass * num.ixx_per_mass, rel * inertia(0, 0));
  EXPECT_NEAR(inertia(1, 1), mass * num.iyy_per_mass, rel * inertia(1, 1));
  EXPECT_NEAR(inertia(2, 2), mass * num.izz_per_mass, rel * inertia(2, 2));
  // Products of inertia vanish by the mirror symmetry about the coordinate planes.
  EXPECT_EQ(inertia(0, 1), 0);
  EXPECT_EQ(inertia(0, 2), 0);
  EXPECT_EQ(inertia(1, 2), 0);
  EXPECT_EQ(inertia(1, 0), 0);
  EXPECT_EQ(inertia(2, 0), 0);
  EXPECT_EQ(inertia(2, 1), 0);
}

TEST(Capsule, InertiaMatchesNumericalIntegrationForSnookie) {
  expect_inertia_matches_lattice(kA, kL);
}

TEST(Capsule, InertiaMatchesNumericalIntegrationForAStubbyCapsule) {
  // L/a = 2.5 instead of Snookie's 5.9: the caps carry most of the mass.
  expect_inertia_matches_lattice(0.2, 0.5);
}

TEST(Capsule, SphereLimit) {
  // L = 2a is a solid sphere: I = 2/5 m a² about every axis.
  for (double a : {0.05, 0.125, 1.0}) {
    const double m = 7.0;
    const math::Mat3 inertia = capsule_inertia(a, 2 * a, m);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(inertia(i, i), 0.4 * m * a * a, 1e-14 * m * a * a) << "a = " << a;
    }
  }
  // And continuously so: a cylinder part 1e-9 a long changes nothing at the 1e-8 level.
  const math::Mat3 almost = capsule_inertia(1.0, 2.0 + 1e-9, 1.0);
  EXPECT_NEAR(almost(0, 0), 0.4, 1e-8);
  EXPECT_NEAR(almost(1, 1), 0.4, 1e-8);
}

TEST(Capsule, LongCylinderLimit) {
  // A capsule with a << L is nearly a solid cylinder of length L: Ixx = m a²/2 and
  // Iyy = m (L²/12 + a²/4). Replacing the two end slices of length a by hemispheres removes
  // mass (2/3)πa³ from x ≈ ±L/2, which to first order in ε = a/L gives
  // Iyy = (m L²/12)(1 - 4ε/3) and Ixx = (m a²/2)(1 - 4ε/15) (derived by hand).
  const double m = 3.0, length = 10.0;
  for (double eps : {1e-3, 1e-4}) {
    const double a = eps * length;
    const math::Mat3 inertia = capsule_inertia(a, length, m);
    const double iyy_cyl = m * (length * length / 12 + a * a / 4);
    const double ixx_cyl = m * a * a / 2;
    // The neglected terms are O(ε²) relative: 2ε² covers them (ε ≤ 1e-3).
    EXPECT_NEAR(inertia(1, 1) / iyy_cyl - 1, -4 * eps / 3, 2 * eps * eps) << "ε = " << eps;
    EXPECT_NEAR(inertia(2, 2) / iyy_cyl - 1, -4 * eps / 3, 2 * eps * eps) << "ε = " << eps;
    EXPECT_NEAR(inertia(0, 0) / ixx_cyl - 1, -4 * eps / 15, 2 * eps * eps) << "ε = " << eps;
  }
}

TEST(Capsule, InertiaIsLinearInMass) {
  const math::Mat3 one = capsule_inertia(kA, kL, 1.0);
  const math::Mat3 snookie = capsule_inertia(kA, kL, 32.234);
  EXPECT_NEAR((snookie - 32.234 * one).norm(), 0, 1e-13);
}

}  // namespace
}  // namespace snookie::hydro
