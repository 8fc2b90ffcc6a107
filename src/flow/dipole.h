// The potential flow of a sphere translating through still, ideal fluid (paper §IV).
#pragma once

#include "math/rotation.h"

namespace snookie::flow {

// Fluid velocity [m/s] at r [m] (relative to the centre) around a sphere of radius a [m] moving
// with velocity V [m/s]: v = a³/(2|r|⁵) [3(V·r) r - |r|² V]. Zero at r = 0.
math::Vec3 dipole_velocity(const math::Vec3& r, const math::Vec3& V, double a);

}  // namespace snookie::flow
