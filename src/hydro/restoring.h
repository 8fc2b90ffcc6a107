// Hydrostatic restoring wrench: weight at the centre of gravity, buoyancy at the centre of
// buoyancy.
#pragma once

#include "math/rotation.h"

namespace snookie::hydro {

// Wrench (force, moment about the centre of gravity) in the body frame [N, N m].
// weight = m g [N], buoyancy = ρ g V [N], r_GB_B = centre of buoyancy relative to the centre
// of gravity in body axes [m]. A centre of gravity below the centre of buoyancy rights the hull.
math::Vec6 restoring_wrench(const math::Quat& q_WB, double weight, double buoyancy,
                            const math::Vec3& r_GB_B);

}  // namespace snookie::hydro
