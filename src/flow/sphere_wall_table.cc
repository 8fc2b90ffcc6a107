#include "flow/sphere_wall_table.h"

#include <algorithm>
#include <cmath>

#include "flow/sphere_wall.h"

namespace snookie::flow {
namespace {

constexpr int kRows = 200;     // h values
constexpr int kColumns = 400;  // s = sqrt(1 + z) values over [0, sqrt 2], at the cells' centres
constexpr int kGhosts = 2;     // before s = 0: the functions are even in s
constexpr double kTolerance = 1e-10;  // of each row's truncation, below its interpolation's
constexpr int kStride = 6;            // the five functions and a zero, in pairs for SIMD

// Four-point Lagrange weights at u in [0, 1) between the stencil's nodes 1 and 2 (of 0..3).
void lagrange4(double u, double* w) {
  w[0] = -u * (u - 1) * (u - 2) / 6;
  w[1] = (u + 1) * (u - 1) * (u - 2) / 2;
  w[2] = -(u + 1) * u * (u - 2) / 2;
  w[3] = (u + 1) * u * (u - 1) / 6;
}

}  // namespace

const SphereWallTable& SphereWallTable::instance() {
  static const SphereWallTable table;
  return table;
}

SphereWallTable::SphereWallTable() {
  rows_ = kRows;
  columns_ = kColumns + kGhosts;
  xi0_ = std::log(kMinH - 1);
  dxi_ = (std::log(kMaxH - 1) - xi0_) / (kRows - 1);
  ds_ = std::sqrt(2.0) / kColumns;
  surface_.resize(static_cast<size_t>(rows_ * columns_ * kStride));
  normal_.resize(static_cast<size_t>(rows_));
  parallel_.resize(static_cast<size_t>(rows_));
  for (int i = 0; i < rows_; ++i) {
    const double h = 1 + std::exp(xi0_ + i * dxi_);
    const int order = sphere_wall_order(h, kTolerance);
    const SphereWallSolution n =
        difference_from_mirror(solve_sphere_wall(h, WallMotion::kNormal, order));
    const SphereWallSolution p =
        difference_from_mirror(solve_sphere_wall(h, WallMotion::kParallel, order));
    normal_[static_cast<size_t>(i)] = n.A;
    parallel_[static_cast<size_t>(i)] = p.A;
    for (int j = 0; j < columns_; ++j) {
      // Column j at s = (j - kGhosts + 1/2) ds; a ghost holds the value at -s.
      const double s = std::abs(j - kGhosts + 0.5) * ds_, z = s * s - 1;
      const double st = s * std::sqrt(2 - s * s);     // sin(t) > 0: no node sits on a pole
      const math::Vec3 at0(st, 0, z), t0(z, 0, -st);  // azimuth 0: r and t directions
      const math::Vec3 at90(0, st, z);                // azimuth 90 deg, where phi = -x
      const math::Vec3 vn = sphere_wall_velocity(n, at0), vp = sphere_wall_velocity(p, at0);
      double* out = &surface_[static_cast<size_t>((i * columns_ + j) * kStride)];
      out[0] = vn.dot(at0);
      out[1] = vn.dot(t0) / st;
      out[2] = vp.dot(at0) / st;
      out[3] = vp.dot(t0);
      out[4] = -sphere_wall_velocity(p, at90).x();
    }
  }
}

SphereWallTable::Rows SphereWallTable::rows(double h) const {
  const double xi = (std::log(std::clamp(h, kMinH, kMaxH) - 1) - xi0_) / dxi_;
  const int k = std::clamp(static_cast<int>(std::floor(xi)), 1, rows_ - 3);
  Rows s{k - 1, {}};
  lagrange4(xi - k, s.w);
  return s;
}

SphereWallTable::Surface SphereWallTable::surface(const Rows& a, double z) const {
  const double u = std::sqrt(std::clamp(1 + z, 0.0, 2.0)) / ds_ - 0.5;  // in node spacings
  const int k = std::min(static_cast<int>(u + 1) - 1, kColumns - 3);    // floor(u), u >= -1/2
  double wt[4];
  lagrange4(u - k, wt);
  const int column = k - 1 + kGhosts;
  using Values = Eigen::Array<double, kStride, 1>;
  Values sum = Values::Zero();
  for (int i = 0; i < 4; ++i) {
    const double* row =
        &surface_[static_cast<size_t>(((a.start + i) * columns_ + column) * kStride)];
    Values s = wt[0] * Values::Map(row);
    for (int j = 1; j < 4; ++j) s += wt[j] * Values::Map(row + j * kStride);
    sum += a.w[i] * s;
  }
  return {sum[0], sum[1], sum[2], sum[3], sum[4]};
}

void SphereWallTable::coefficients(double h, Eigen::VectorXd& normal,
                                   Eigen::VectorXd& parallel) const {
  const Rows a = rows(h);
  Eigen::Index order = 0;  // the rows nearest the wall are the longest
  for (int i = 0; i < 4; ++i)
    order = std::max(order, normal_[static_cast<size_t>(a.start + i)].size());
  normal = Eigen::VectorXd::Zero(order);
  parallel = Eigen::VectorXd::Zero(order);
  for (int i = 0; i < 4; ++i) {
    const Eigen::VectorXd& n = normal_[static_cast<size_t>(a.start + i)];
    const Eigen::VectorXd& p = parallel_[static_cast<size_t>(a.start + i)];
    normal.head(n.size()) += a.w[i] * n;
    parallel.head(p.size()) += a.w[i] * p;
  }
}

}  // namespace snookie::flow
