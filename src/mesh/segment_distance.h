// Closest points between a segment and a triangle or an axis-aligned box, exactly (up to
// rounding): what the hull's clearance needs, the hull being the segment of its axis swept by
// its radius.
#pragma once

#include "math/rotation.h"
#include "mesh/mesh_query.h"

namespace snookie::mesh {

// The closest points of segment p0 + s (p1 - p0), s in [0, 1], and triangle (a, b, c): the
// parameter s, the point on the triangle (with the feature it lies on, as
// closest_point_on_triangle gives it for the segment's point) and the squared distance [m²].
// Zero where the segment meets the triangle.
struct SegmentTrianglePoint {
  double s = 0;
  TrianglePoint on_triangle;
  double distance2 = 0;
};
SegmentTrianglePoint closest_segment_triangle(const math::Vec3& p0, const math::Vec3& p1,
                                              const math::Vec3& a, const math::Vec3& b,
                                              const math::Vec3& c);

// The smallest squared distance from segment p0 + s (p1 - p0), s in [0, 1], to the box
// [lo, hi] [m²], and the s where it is reached (the smallest such s when it is not unique, as
// along a face); 0 where the segment meets the box. The squared distance is a convex piecewise
// quadratic in s whose pieces change where the segment crosses a face's plane, so each piece
// is minimised in closed form.
double segment_box_distance2(const math::Vec3& p0, const math::Vec3& p1, const math::Vec3& lo,
                             const math::Vec3& hi, double* s_at = nullptr);

}  // namespace snookie::mesh
