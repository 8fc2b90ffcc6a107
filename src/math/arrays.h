// Between Eigen's vectors and quaternions and the plain arrays of the value types that users
// see (snookie/types.h, snookie/outcome.h).
#pragma once

#include "math/rotation.h"
#include "snookie/types.h"

namespace snookie::math {

inline snookie::Vec3 to_array(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline snookie::Quat to_array(const Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Vec3 from_array(const snookie::Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace snookie::math
