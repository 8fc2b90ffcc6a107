#include "hydro/drag.h"

#include <algorithm>
#include <cmath>

namespace snookie::hydro {

namespace {

// Eq (15) and the skin friction: the drag strip theory leaves as it is.
math::Vec3 forward_and_friction(const math::Vec3& v_B, double density, const DragParams& p) {
  const double q_f = 0.5 * density * p.c_forward * p.area_forward;
  const math::Vec3 forward(-q_f * std::abs(v_B.x()) * v_B.x(), 0, 0);
  if (p.skin_friction == 0) return forward;
  return forward - p.skin_friction * std::sqrt(v_B.norm()) * v_B;
}

}  // namespace

math::Vec3 drag_force(const math::Vec3& v_B, double density, const DragParams& p) {
  const double q_s = 0.5 * density * p.c_side * p.area_side;
  const double v_side = std::sqrt(v_B.y() * v_B.y() + v_B.z() * v_B.z());
  return forward_and_friction(v_B, density, p) +
         math::Vec3(0, -q_s * v_B.y() * v_side, -q_s * v_B.z() * v_side);
}

namespace {

// Eight-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kNode[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                             -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                             0.7966664774136267,  0.9602898564975363};
constexpr double kWeight[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                               0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

// Adds a strip at ξ of width b and length dξ: its force -b |u⊥| u⊥ dξ (times ½ρ c_sd later) and
// its moment ξ e_x × dF.
void add_strip(const math::Vec3& v, const math::Vec3& w, double xi, double width, double dxi,
               math::Vec3& force, math::Vec3& moment) {
  const double uy = v.y() + w.z() * xi, uz = v.z() - w.y() * xi;
  const double k = -width * std::sqrt(uy * uy + uz * uz) * dxi;
  force.y() += k * uy;
  force.z() += k * uz;
  moment.y() -= xi * k * uz;  // (ξ, 0, 0) × (0, Fy, Fz) = (0, -ξ Fz, ξ Fy)
  moment.z() += xi * k * uy;
}

// ∫ over [lo, hi] of the cylinder's strips (width 2a).
void add_cylinder(const math::Vec3& v, const math::Vec3& w, double a, double lo, double hi,
                  math::Vec3& force, math::Vec3& moment) {
  if (hi <= lo) return;
  const double mid = (lo + hi) / 2, half = (hi - lo) / 2;
  for (int i = 0; i < 8; ++i)
    add_strip(v, w, mid + half * kNode[i], 2 * a, half * kWeight[i], force, moment);
}

}  // namespace

math::Vec6 drag_wrench(const math::Vec3& v_B, const math::Vec3& w_B, double density,
                       const DragParams& p) {
  math::Vec6 out = math::Vec6::Zero();
  if (!p.strip_theory) {
    out.head<3>() = drag_force(v_B, density, p);
    return out;
  }
  // The strips replace eq (16); eq (15) and the skin friction stay.
  out.head<3>() = forward_and_friction(v_B, density, p);
  const double a = p.radius, c = p.length / 2 - a;  // the caps' centres at ±c
  math::Vec3 force = math::Vec3::Zero(), moment = math::Vec3::Zero();
  // The cylinder, split where the cross-flow's magnitude is least (its kink when it vanishes).
  const double w2 = w_B.y() * w_B.y() + w_B.z() * w_B.z();
  const double least =
      w2 > 0 ? std::clamp((w_B.y() * v_B.z() - w_B.z() * v_B.y()) / w2, -c, c) : 0.0;
  add_cylinder(v_B, w_B, a, -c, least, force, moment);
  add_cylinder(v_B, w_B, a, least, c, force, moment);
  // The caps, ξ = ±(c + a sin t), width 2a cos t, dξ = a cos t dt, t in [0, π/2].
  for (int i = 0; i < 8; ++i) {
    const double t = M_PI / 4 * (1 + kNode[i]), dt = M_PI / 4 * kWeight[i];
    const double width = 2 * a * std::cos(t), dxi = a * std::cos(t) * dt;
    add_strip(v_B, w_B, c + a * std::sin(t), width, dxi, force, moment);
    add_strip(v_B, w_B, -c - a * std::sin(t), width, dxi, force, moment);
  }
  const double q = 0.5 * density * p.c_side;
  out.segment<3>(0) += q * force;
  out.segment<3>(3) += q * moment;
  return out;
}

}  // namespace snookie::hydro
