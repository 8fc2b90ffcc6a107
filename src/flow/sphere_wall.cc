#include "flow/sphere_wall.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "flow/legendre.h"

namespace snookie::flow {
namespace {

int azimuthal_order(WallMotion m) { return m == WallMotion::kNormal ? 0 : 1; }

// The reflection in the wall z = -h, of a point and of a vector.
math::Vec3 mirror_point(const math::Vec3& p, double h) { return {p.x(), p.y(), -2 * h - p.z()}; }
math::Vec3 mirror_vector(const math::Vec3& v) { return {v.x(), v.y(), -v.z()}; }

// E_l (l = 1..L) at q (not the origin) and their gradients, into pot[l - 1] and the rows of
// grad. m = 0: E_l = r^-(l+1) P_l(x); m = 1: E_l = r^-(l+1) sin(t) P_l'(x) cos(phi), x = cos(t).
class Harmonics {
 public:
  Harmonics(int m, int order)
      : m_(m), order_(order), p_(order + 1), dp_(order + 1), d2p_(order + 1) {}

  void evaluate(const math::Vec3& q, Eigen::VectorXd* pot, Eigen::MatrixX3d* grad) {
    const double r = q.norm(), rho = std::hypot(q.x(), q.y());
    const double x = std::clamp(q.z() / r, -1.0, 1.0), s = rho / r;
    const double cp = rho > 0 ? q.x() / rho : 1, sp = rho > 0 ? q.y() / rho : 0;
    const math::Vec3 er(s * cp, s * sp, x), et(x * cp, x * sp, -s), ep(-sp, cp, 0);
    legendre(order_, x, p_.data(), dp_.data(), d2p_.data());
    double rl = 1 / r;  // r^-(l+1), from l = 0
    for (int l = 1; l <= order_; ++l) {
      rl /= r;
      const double rl1 = rl / r;  // r^-(l+2)
      double e, gr, gt, gp;
      if (m_ == 0) {
        e = rl * p_[l];
        gr = -(l + 1) * rl1 * p_[l];
        gt = -rl1 * s * dp_[l];
        gp = 0;
      } else {
        e = rl * s * dp_[l] * cp;
        gr = -(l + 1) * rl1 * s * dp_[l] * cp;
        gt = rl1 * (x * dp_[l] - s * s * d2p_[l]) * cp;
        gp = -rl1 * dp_[l] * sp;
      }
      if (pot) (*pot)[l - 1] = e;
      if (grad) grad->row(l - 1) = (gr * er + gt * et + gp * ep).transpose();
    }
  }

 private:
  int m_, order_;
  std::vector<double> p_, dp_, d2p_;
};

// The Galerkin system of the sphere's no-flux condition, row k (k = 1..L) divided by the norm
// of P_k^m: D A + G A = b, with D = diag(-(k+1)) the sphere's own harmonics, G the radial
// velocity of the images projected on P_k^m, b the motion's (the first row only).
struct System {
  Eigen::VectorXd D, b;
  Eigen::MatrixXd G;
};
System assemble(double h, WallMotion motion, int order) {
  const int m = azimuthal_order(motion);
  const int L = order;
  const GaussRule rule = gauss_legendre(L + 40);  // the image field is smooth on the sphere
  const auto Q = static_cast<Eigen::Index>(rule.x.size());
  Harmonics harmonics(m, L);
  Eigen::MatrixX3d grad(L, 3);
  std::vector<double> p(L + 1), dp(L + 1), d2p(L + 1);
  // G = W^T R: W(q, k) the weight times P_k^m(x_q) over its norm, R(q, l) the radial velocity
  // of image l at node q.
  Eigen::MatrixXd W(Q, L), R(Q, L);
  for (Eigen::Index q = 0; q < Q; ++q) {
    const double x = rule.x[static_cast<size_t>(q)], s = std::sqrt(1 - x * x);
    const math::Vec3 point(s, 0, x);  // on the sphere, azimuth 0
    harmonics.evaluate(mirror_point(point, h), nullptr, &grad);
    R.row(q) = (grad * mirror_vector(point)).transpose();  // point . (M grad) = (M point) . grad
    legendre(L, x, p.data(), dp.data(), d2p.data());
    for (int k = 1; k <= L; ++k) {
      // P_k^m(x) over its norm: 2/(2k+1) (m = 0), 2k(k+1)/(2k+1) (m = 1).
      const double pk =
          m == 0 ? p[k] * (2 * k + 1) / 2.0 : s * dp[k] * (2 * k + 1) / (2.0 * k * (k + 1));
      W(q, k - 1) = rule.w[static_cast<size_t>(q)] * pk;
    }
  }
  System sys;
  sys.G = W.transpose() * R;
  sys.D.resize(L);
  for (int k = 1; k <= L; ++k) sys.D[k - 1] = -(k + 1);
  sys.b = Eigen::VectorXd::Zero(L);
  sys.b[0] = 1;
  return sys;
}

void check(double h, int order) {
  if (!(h > 1) || !std::isfinite(h))
    throw std::invalid_argument("sphere-wall flow: expected h > 1 (centre-to-wall over radius)");
  if (order < 1) throw std::invalid_argument("sphere-wall flow: expected an order >= 1");
}

}  // namespace

int sphere_wall_order(double h, double tolerance) {
  if (!(h > 1)) throw std::invalid_argument("sphere_wall_order: expected h > 1");
  const double limit = h - std::sqrt(h * h - 1);  // the image system's limit point
  return std::max(4, static_cast<int>(std::ceil(std::log(tolerance) / std::log(limit))) + 8);
}

SphereWallSolution solve_sphere_wall(double h, WallMotion motion, int order) {
  if (order == 0 && h > 1) order = sphere_wall_order(h);
  check(h, order);
  const System sys = assemble(h, motion, order);
  Eigen::MatrixXd M = sys.G;
  M.diagonal() += sys.D;
  return {h, motion, M.partialPivLu().solve(sys.b)};
}

SphereWallSolution reflect_sphere_wall(double h, WallMotion motion, int order, int reflections) {
  check(h, order);
  const System sys = assemble(h, motion, order);
  Eigen::VectorXd A = sys.b.cwiseQuotient(sys.D);  // the free sphere: A_1 = -1/2
  for (int i = 0; i < reflections; ++i) A = (sys.b - sys.G * A).cwiseQuotient(sys.D);
  return {h, motion, A};
}

SphereWallSolution difference_from_mirror(SphereWallSolution s) {
  s.A[0] += 0.5;
  return s;
}

math::Vec3 sphere_wall_velocity(const SphereWallSolution& s, const math::Vec3& p) {
  const int L = static_cast<int>(s.A.size());
  Harmonics harmonics(azimuthal_order(s.motion), L);
  Eigen::MatrixX3d grad(L, 3);
  harmonics.evaluate(p, nullptr, &grad);
  math::Vec3 v = (grad.transpose() * s.A);
  harmonics.evaluate(mirror_point(p, s.h), nullptr, &grad);
  v += mirror_vector(grad.transpose() * s.A);
  return v;
}

double sphere_wall_potential(const SphereWallSolution& s, const math::Vec3& p) {
  const int L = static_cast<int>(s.A.size());
  Harmonics harmonics(azimuthal_order(s.motion), L);
  Eigen::VectorXd e(L);
  harmonics.evaluate(p, &e, nullptr);
  double phi = e.dot(s.A);
  harmonics.evaluate(mirror_point(p, s.h), &e, nullptr);
  return phi + e.dot(s.A);
}

double sphere_wall_added_mass(const SphereWallSolution& s) {
  // C_m = -(3/(4 pi)) times the integral of phi (V.r) over the unit sphere, with phi = f(t) for
  // normal motion (V.r = cos t) and f(t) cos(phi) for parallel (V.r = sin t cos(phi)).
  const GaussRule rule = gauss_legendre(2 * static_cast<int>(s.A.size()) + 40);
  double sum = 0;
  for (size_t q = 0; q < rule.x.size(); ++q) {
    const double x = rule.x[q], sn = std::sqrt(1 - x * x);
    const double f = sphere_wall_potential(s, math::Vec3(sn, 0, x));
    sum += rule.w[q] * f * (s.motion == WallMotion::kNormal ? x : sn);
  }
  return s.motion == WallMotion::kNormal ? -1.5 * sum : -0.75 * sum;
}

}  // namespace snookie::flow
