// Kirchhoff's equations of a rigid body in an ideal fluid (paper eqs 12-14).
#pragma once

#include "math/rotation.h"

namespace snookie::hydro {

// Velocity-coupled (Coriolis, centripetal and Munk) terms C(ν)ν of eqs (12)-(13) for the
// virtual mass μ = M_RB + M_A (eq 14) and body velocities ν = (V, Ω). With the impulses
// p1 = μ_top ν and p2 = μ_bottom ν:  C(ν)ν = (Ω × p1, Ω × p2 + V × p1).
// The equations of motion are then μ ν̇ = τ - C(ν)ν.
math::Vec6 kirchhoff_bias(const math::Mat6& mu, const math::Vec6& nu);

// Body accelerations ν̇ from μ ν̇ = τ - C(ν)ν, given μ⁻¹ (μ is constant in the body frame).
math::Vec6 body_acceleration(const math::Mat6& mu, const math::Mat6& mu_inv, const math::Vec6& nu,
                             const math::Vec6& tau);

// Kinetic energy of body plus fluid, ½ νᵀ μ ν [J]; conserved in an ideal fluid without forces.
double kinetic_energy(const math::Mat6& mu, const math::Vec6& nu);

}  // namespace snookie::hydro
