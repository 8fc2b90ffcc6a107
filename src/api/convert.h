// Between the public plain structs and the simulator's Eigen types.
#pragma once

#include "math/rotation.h"
#include "snookie/types.h"

namespace snookie::api {

inline Vec3 to_public(const math::Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline math::Vec3 to_eigen(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Quat to_public(const math::Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace snookie::api
