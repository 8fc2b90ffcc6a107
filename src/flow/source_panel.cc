#include "flow/source_panel.h"

#include <cmath>
#include <stdexcept>

namespace snookie::flow {
namespace {

constexpr double kFourPi = 4 * M_PI;

// The solid angle of triangle (a, b, c) seen from x, signed: positive when x lies on the side
// the triangle's counter-clockwise normal points to (Van Oosterom and Strackee).
double solid_angle(const math::Vec3& a, const math::Vec3& b, const math::Vec3& c,
                   const math::Vec3& x) {
  const math::Vec3 r1 = a - x, r2 = b - x, r3 = c - x;
  const double l1 = r1.norm(), l2 = r2.norm(), l3 = r3.norm();
  const double det = r1.dot(r2.cross(r3));
  const double den = l1 * l2 * l3 + r1.dot(r2) * l3 + r1.dot(r3) * l2 + r2.dot(r3) * l1;
  return -2 * std::atan2(det, den);  // det < 0 for x on the normal's side
}

double polygon_solid_angle(const SourcePanel& p, const math::Vec3& x) {
  double omega = solid_angle(p.vertex[0], p.vertex[1], p.vertex[2], x);
  if (p.count == 4) omega += solid_angle(p.vertex[0], p.vertex[2], p.vertex[3], x);
  return omega;
}

// The integral of 1/|x - y| along edge k (positive), and the edge's outward normal in the plane.
struct Edge {
  double log;
  math::Vec3 nu;
  math::Vec3 start;
  bool inside(const math::Vec3& x) const { return (start - x).dot(nu) >= 0; }
};
Edge edge(const SourcePanel& p, int k, const math::Vec3& x) {
  const math::Vec3& a = p.vertex[k];
  const math::Vec3& b = p.vertex[(k + 1) % p.count];
  const math::Vec3 t = b - a;
  const double d = t.norm();
  const double s = (a - x).norm() + (b - x).norm();
  return {std::log((s + d) / (s - d)), (t / d).cross(p.normal), a};
}

}  // namespace

SourcePanel make_source_panel(const math::Vec3& a0, const math::Vec3& b0, const math::Vec3& c0,
                              const math::Vec3& d0) {
  SourcePanel p;
  p.count = (d0 - c0).norm() == 0 || (d0 - a0).norm() == 0 ? 3 : 4;
  math::Vec3 a = a0, b = b0, c = c0, d = d0;
  if (p.count == 4) {
    // A quadrilateral onto its mean plane (the normal from its diagonals, through the vertices'
    // mean), so that the formulas' planar polygon is the one the vertices describe.
    const math::Vec3 n = (c - a).cross(d - b).normalized(), m = (a + b + c + d) / 4;
    for (math::Vec3* v : {&a, &b, &c, &d}) *v -= (*v - m).dot(n) * n;
  }
  p.vertex = {a, b, c, d};
  const math::Vec3 n = p.count == 3 ? (b - a).cross(c - a) : (c - a).cross(d - b);
  if (!(n.norm() > 0)) throw std::invalid_argument("source panel: degenerate (no area)");
  p.area = n.norm() / 2;
  p.normal = n.normalized();
  // The centroid of the area: the triangles' centroids weighted by their areas.
  const double a1 = (b - a).cross(c - a).norm() / 2;
  const math::Vec3 g1 = (a + b + c) / 3;
  if (p.count == 3) {
    p.centroid = g1;
  } else {
    const double a2 = (c - a).cross(d - a).norm() / 2;
    p.centroid = (a1 * g1 + a2 * (a + c + d) / 3) / (a1 + a2);
  }
  return p;
}

SourcePanel make_source_panel(const math::Vec3& a, const math::Vec3& b, const math::Vec3& c) {
  return make_source_panel(a, b, c, c);
}

math::Vec3 source_panel_velocity(const SourcePanel& p, const math::Vec3& x) {
  math::Vec3 in_plane = math::Vec3::Zero();
  for (int k = 0; k < p.count; ++k) {
    const Edge e = edge(p, k, x);
    in_plane += e.log * e.nu;
  }
  const double z = (x - p.centroid).dot(p.normal);
  // On the panel's plane (to rounding) the solid angle jumps: the limit from the normal's side
  // is 2 pi inside the polygon and 0 outside it.
  double omega;
  if (std::abs(z) <= 1e-12 * std::sqrt(p.area)) {
    bool inside = true;
    for (int k = 0; k < p.count; ++k) inside = inside && edge(p, k, x).inside(x);
    omega = inside ? 2 * M_PI : 0.0;
  } else {
    omega = polygon_solid_angle(p, x);
  }
  return (in_plane + omega * p.normal) / kFourPi;
}

double source_panel_potential(const SourcePanel& p, const math::Vec3& x) {
  // integral dS/|x - y| = sum_k P_k L_k - |z| |Omega|, with P_k the signed in-plane distance
  // from x's foot to edge k's line (positive on the inside).
  double sum = 0;
  for (int k = 0; k < p.count; ++k) {
    const Edge e = edge(p, k, x);
    sum += (e.start - x).dot(e.nu) * e.log;
  }
  const double z = (x - p.centroid).dot(p.normal);
  if (z != 0) sum -= std::abs(z) * std::abs(polygon_solid_angle(p, x));
  return -sum / kFourPi;
}

}  // namespace snookie::flow
