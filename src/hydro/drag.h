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
};

// Drag force in the body frame [N] for the body-frame velocity v_B [m/s] of the hull centre:
// eq (15) F_x = -½ρ c_fd A_f |V1| V1, eq (16) F_yz = -½ρ c_sd A_s (V2, V3) sqrt(V2² + V3²);
// plus the skin friction -k |V|^(1/2) V when p.skin_friction = k > 0.
math::Vec3 drag_force(const math::Vec3& v_B, double density, const DragParams& p);

}  // namespace snookie::hydro
