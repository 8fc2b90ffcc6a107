// The potential flow of a sphere translating through still, ideal fluid (paper §IV).
#pragma once

#include "math/rotation.h"

namespace snookie::flow {

// Fluid velocity [m/s] at r [m] (relative to the centre) around a sphere of radius a [m] moving
// with velocity V [m/s]: v = a³/(2|r|⁵) [3(V·r) r - |r|² V]. Zero at r = 0.
math::Vec3 dipole_velocity(const math::Vec3& r, const math::Vec3& V, double a);

// A batch of points or velocities, one per row (x, y, z columns): the structure of arrays that
// the sensor stage evaluates its eight sensors in. Fixed size, so it lives on the stack.
inline constexpr int kBatch = 8;
using PointBatch = Eigen::Matrix<double, kBatch, 3>;

// dipole_velocity at every row of r [m] (world points, not relative) for a sphere centred at
// `center` [m], added to v [m/s]. Same arithmetic, in the same order, as dipole_velocity.
void add_dipole_velocities(const PointBatch& r, const math::Vec3& center, const math::Vec3& V,
                           double a, PointBatch& v);

}  // namespace snookie::flow
