// The hull's motion in water between contacts: eqs (12)-(16) with the restoring wrench, as an
// ODE in the pose and body velocities, and one fourth-order Runge-Kutta step of it.
#pragma once

#include "hydro/drag.h"
#include "math/rotation.h"

namespace snookie::hydro {

// What moves the hull besides thrust: the virtual mass μ (eq 14) about G and its inverse, the
// drag of eqs (15)-(16) acting at the hull centre, weight at G and buoyancy at the hull centre.
// References into the Model: a view built per call.
struct HullPlant {
  const math::Mat6& mu;
  const math::Mat6& mu_inv;
  const DragParams& drag;
  const math::Vec3& r_GB;  // hull centre (centre of buoyancy) relative to G, body axes [m]
  double density;          // ρ [kg/m³]
  double weight;           // m g [N]
  double buoyancy;         // ρ g V [N]
};

// The hull's state: position of G, orientation, and body velocities ν = (V, Ω).
struct HullState {
  math::Vec3 p_WB = math::Vec3::Zero();  // [m]
  math::Quat q_WB = math::Quat::Identity();
  math::Vec6 nu = math::Vec6::Zero();  // [m/s, rad/s]
};

// Drag (at the hull centre, with that point's velocity) and restoring wrench about G, body axes
// [N, N m].
struct HullWrench {
  math::Vec6 drag, restoring;
};
HullWrench hull_wrench(const HullPlant& plant, const math::Quat& q_WB, const math::Vec6& nu);

// ν̇ from μ ν̇ = τ - C(ν)ν with τ = thrust + drag + restoring (body axes).
math::Vec6 hull_acceleration(const HullPlant& plant, const math::Quat& q_WB, const math::Vec6& nu,
                             const math::Vec6& tau_thrust);

// One classical fourth-order Runge-Kutta step of dt [s] for ṗ = R V, q̇ = ½ q ⊗ (0, Ω) and ν̇
// above, the thrust held over the step; `nu_dot` is ν̇ at the start (the first stage, which the
// wrench stage has computed). The quaternion is renormalised at each stage and at the end, which
// keeps it on the unit sphere without lowering the order. Error per step O(dt⁵), over a fixed
// time O(dt⁴).
HullState rk4_step(const HullPlant& plant, const HullState& x, const math::Vec6& tau_thrust,
                   const math::Vec6& nu_dot, double dt);

}  // namespace snookie::hydro
