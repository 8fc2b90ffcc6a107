// Rigid-body mass properties of Snookie's hull: a uniform capsule along the body x axis.
#pragma once

#include "math/rotation.h"

namespace snookie::hydro {

// Volume [m³] of a capsule of radius a [m] and overall length L [m] (L >= 2a): a cylinder of
// length L - 2a with two hemispherical caps. With neutral buoyancy the paper's mass (§V-A) is
// m = ρ·capsule_volume(a, L) = ρπ[4a³/3 + a²(L - 2a)].
double capsule_volume(double a, double length);

// Inertia [kg m²] about the centre of a uniform capsule of total mass m [kg], axis along x:
//   cylinder part m_c = m·πa²h/V, caps m_s = m·(4/3)πa³/V, h = L - 2a,
//   Ixx = m_c a²/2 + m_s 2a²/5,
//   Iyy = Izz = m_c (h²/12 + a²/4) + m_s (2a²/5 + h²/4 + 3ah/8)
// (each hemisphere's centroid sits 3a/8 from its flat face; parallel-axis theorem).
math::Mat3 capsule_inertia(double a, double length, double mass);

}  // namespace snookie::hydro
