#include "mesh/segment_distance.h"

#include <algorithm>
#include <array>
#include <limits>

namespace snookie::mesh {
namespace {

using math::Vec3;

// Closest points of segments p0 + s d1 and q0 + t d2 (s, t in [0, 1]); d2 is not zero (a
// triangle's edge). Returns s and t; the classic derivation (Ericson, Real-Time Collision
// Detection, 5.1.9): the closest points of the two lines, clamped to the segments in turn.
std::array<double, 2> closest_segment_segment(const Vec3& p0, const Vec3& d1, const Vec3& q0,
                                              const Vec3& d2) {
  const Vec3 r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a == 0) return {0.0, std::clamp(f / e, 0.0, 1.0)};
  const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
  double s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return {s, t};
}

}  // namespace

SegmentTrianglePoint closest_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a,
                                              const Vec3& b, const Vec3& c) {
  const Vec3 d = p1 - p0;
  SegmentTrianglePoint best;
  best.distance2 = std::numeric_limits<double>::infinity();
  auto consider = [&](double s) {
    const Vec3 x = p0 + s * d;
    const TrianglePoint tp = closest_point_on_triangle(x, a, b, c);
    const double d2 = (x - tp.point).squaredNorm();
    if (d2 < best.distance2) best = {s, tp, d2};
  };
  // Where the segment crosses the triangle's plane inside the triangle, they meet.
  const Vec3 n = (b - a).cross(c - a);
  const double h0 = n.dot(p0 - a), h1 = n.dot(p1 - a);
  if ((h0 <= 0 && h1 >= 0) || (h0 >= 0 && h1 <= 0)) {
    if (h0 != h1) {
      const double s = h0 / (h0 - h1);
      const Vec3 x = p0 + s * d;
      if (n.dot((b - a).cross(x - a)) >= 0 && n.dot((c - b).cross(x - b)) >= 0 &&
          n.dot((a - c).cross(x - c)) >= 0) {
        best = {s, closest_point_on_triangle(x, a, b, c), 0.0};
        best.on_triangle.point = x;
        return best;
      }
    }
  }
  // Otherwise the closest points are an end of the segment and the triangle, or the segment
  // and one of the triangle's edges (two convex sets are nearest at a pair of features).
  consider(0);
  consider(1);
  const Vec3* corners[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Vec3& from = *corners[k];
    const Vec3& to = *corners[(k + 1) % 3];
    consider(closest_segment_segment(p0, d, from, to - from)[0]);
  }
  return best;
}

double segment_box_distance2(const Vec3& p0, const Vec3& p1, const Vec3& lo, const Vec3& hi,
                             double* s_at) {
  const Vec3 d = p1 - p0;
  // The parameters where the segment crosses a face's plane, between 0 and 1.
  std::array<double, 8> cuts{};
  int n = 0;
  cuts[n++] = 0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) continue;
    for (const double plane : {lo[k], hi[k]}) {
      const double s = (plane - p0[k]) / d[k];
      if (!(s > 0 && s < 1)) continue;
      int j = n++;  // kept sorted: an insertion sort of at most six
      for (; j > 1 && cuts[j - 1] > s; --j) cuts[j] = cuts[j - 1];
      cuts[j] = s;
    }
  }
  cuts[n++] = 1;
  double best = std::numeric_limits<double>::infinity(), best_s = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double u = cuts[i], v = cuts[i + 1], mid = 0.5 * (u + v);
    // On this piece each axis is below, inside or above the box throughout; below, the gap is
    // lo - x(s) = alpha + beta s, above x(s) - hi. The squared distance is A s² + 2 B s + C,
    // least at s = -B / A.
    double qa = 0, qb = 0;
    bool outside = false;
    for (int k = 0; k < 3; ++k) {
      const double x = p0[k] + mid * d[k];
      double alpha = 0, beta = 0;
      if (x < lo[k]) {
        alpha = lo[k] - p0[k], beta = -d[k];
      } else if (x > hi[k]) {
        alpha = p0[k] - hi[k], beta = d[k];
      } else {
        continue;
      }
      qa += beta * beta, qb += alpha * beta;
      outside = true;
    }
    if (!outside) {  // the piece is in the box (its ends on faces, where rounding could show)
      best = 0, best_s = mid;
      break;
    }
    const double s = qa > 0 ? std::clamp(-qb / qa, u, v) : u;
    // Evaluated from the gaps themselves, which stay exact where the expanded form cancels.
    double g = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = p0[k] + s * d[k];
      const double gap = std::max({lo[k] - x, x - hi[k], 0.0});
      g += gap * gap;
    }
    if (g < best) best = g, best_s = s;
  }
  if (s_at) *s_at = best_s;
  return best;
}

}  // namespace snookie::mesh
