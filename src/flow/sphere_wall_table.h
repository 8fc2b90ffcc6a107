// The exact sphere-wall flow (flow/sphere_wall.h) on the sphere's surface, tabulated once as its
// difference from the paper's mirror model: the sensor stage's fast path for flow_model: exact.
//
// The difference depends on the centre-to-wall distance over the radius, h, and the polar angle
// t from the wall's normal only (per unit of each motion's speed). Five functions of (h, t), each
// analytic in z = cos(t) (so that the sensor stage needs no inverse trigonometry): for normal
// motion the radial component and the polar one over sin(t); for parallel motion, with phi the
// azimuth from the motion's direction, the radial component over sin(t) cos(phi), the polar one
// over cos(phi) and the azimuthal one over sin(phi). The grid is uniform in ln(h - 1) from
// h = 1.002 to 60 and in sqrt(1 + z), which resolves the side facing the wall, where the flow
// changes fastest; four-point Lagrange interpolation in each. Beyond h = 60 the mirror model is
// exact to 1e-6 |V|; below h = 1.002 (a gap of 0.2 % of the radius) the table's end is used.
// tests/flow/sphere_wall_table_test.cc measures the interpolation error.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace snookie::flow {

class SphereWallTable {
 public:
  static constexpr double kMinH = 1.002, kMaxH = 60.0;

  // The table, built at its first use (about a second on one core), then shared.
  static const SphereWallTable& instance();

  // exact - mirror on the unit sphere, per unit speed of each motion [|V|].
  struct Surface {
    double ur_normal;    // radial, normal motion
    double ut_normal;    // polar over sin(t), normal motion
    double ur_parallel;  // radial over sin(t) cos(phi), parallel motion
    double ut_parallel;  // polar over cos(phi), parallel motion
    double up_parallel;  // azimuthal over sin(phi), parallel motion
  };
  // The interpolation's place in h, clamped to [kMinH, kMaxH]: found once per plane.
  struct Rows {
    int start;
    double w[4];
  };
  Rows rows(double h) const;
  // The difference at h, at the polar angle whose cosine is z.
  Surface surface(const Rows& h, double z) const;
  Surface surface(double h, double z) const { return surface(rows(h), z); }

  // The difference of the multipole coefficients (A - A_mirror) at h, interpolated in h as the
  // surface values are, for points off the surface: normal and parallel motion.
  void coefficients(double h, Eigen::VectorXd& normal, Eigen::VectorXd& parallel) const;

 private:
  SphereWallTable();

  int rows_ = 0, columns_ = 0;  // h values; sqrt(1 + z) values, with two ghosts before 0
  double xi0_ = 0, dxi_ = 0, ds_ = 0;
  std::vector<double> surface_;                     // 5 values per (row, column)
  std::vector<Eigen::VectorXd> normal_, parallel_;  // A - A_mirror per row
};

}  // namespace snookie::flow
