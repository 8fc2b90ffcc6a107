// Quadratic viscous drag of the hull (paper eqs 15-16).
#pragma once

#include "math/rotation.h"

namespace snookie::hydro {

struct DragParams {
  double c_forward = 0.3;   // c_fd [-]
  double c_side = 0.3;      // c_sd [-]
  double area_forward = 0;  // A_f = πa² [m²]
  double area_side = 0;     // A_s = πa² + 2a(L - 2a) [m²]
  // Laminar (Blasius) skin friction on the wetted area S, F = -k |V|^(1/2) V with
  // k = 0.664 ρ S √(ν/L) [N (s/m)^(3/2)]; 0 without (the paper's model).
  double skin_friction = 0;
  // Cross-flow drag by strip theory (not in the paper's model): eq (16)'s side drag summed over
  // the hull's strips, each with its own cross-flow velocity, which damps yaw and pitch. It needs
  // the capsule's radius and overall length; with the hull not rotating it is eq (16) exactly.
  bool strip_theory = false;
  double radius = 0, length = 0;  // a, L [m]
};

// Drag force in the body frame [N] for the body-frame velocity v_B [m/s] of the hull centre:
// eq (15) F_x = -½ρ c_fd A_f |V1| V1, eq (16) F_yz = -½ρ c_sd A_s (V2, V3) sqrt(V2² + V3²);
// plus the skin friction -k |V|^(1/2) V when p.skin_friction = k > 0.
math::Vec3 drag_force(const math::Vec3& v_B, double density, const DragParams& p);

// The drag's force [N] and moment about the hull centre [N m], body frame, for the centre's
// velocity v_B and the angular velocity w_B [rad/s]. Without strip theory: drag_force and no
// moment. With it, the side force and moment are
//   (F_y, F_z) = -½ρ c_sd ∫ b(ξ) |u⊥(ξ)| u⊥(ξ) dξ,   M = ∫ ξ e_x × dF,
// u⊥(ξ) = (V2 + Ω3 ξ, V3 - Ω2 ξ) the cross-flow of the strip at ξ along the axis and b(ξ) the
// capsule's width there (∫ b dξ = A_s); Gauss-Legendre on the cylinder (split where |u⊥| is
// least) and on the caps (in their polar angle, where the width is smooth).
math::Vec6 drag_wrench(const math::Vec3& v_B, const math::Vec3& w_B, double density,
                       const DragParams& p);

}  // namespace snookie::hydro
