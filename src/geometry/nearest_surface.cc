#include "geometry/nearest_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/mesh_query.h"
#include "mesh/segment_distance.h"

namespace snookie::geometry {
namespace {

using math::Vec3;

// A unit vector perpendicular to a (unit), for the degenerate point on a cylinder's axis.
Vec3 any_perpendicular(const Vec3& a) {
  const Vec3 t = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (t - a.dot(t) * a).normalized();
}

SurfacePoint query(const Wall& w, const Vec3& p) {
  const double d = w.normal.dot(p - w.point);
  return {p - d * w.normal, w.normal, d};
}

SurfacePoint query(const Sphere& s, const Vec3& p) {
  const Vec3 r = p - s.center;
  const double n = r.norm();
  const Vec3 dir = n > 0 ? Vec3(r / n) : Vec3::UnitZ();
  return {s.center + s.radius * dir, dir, n - s.radius};
}

SurfacePoint query(const Box& b, const Vec3& p) {
  const math::Mat3 R = b.rotation.toRotationMatrix();
  const Vec3 q = R.transpose() * (p - b.center);  // box frame
  const Vec3& h = b.half_extents;
  const Vec3 clamped = q.cwiseMax(-h).cwiseMin(h);
  const Vec3 diff = q - clamped;
  const double outside = diff.norm();
  if (outside > 0) {
    return {b.center + R * clamped, R * (diff / outside), outside};
  }
  // Inside: the nearest face.
  int axis = 0;
  double depth = h[0] - std::abs(q[0]);
  for (int i = 1; i < 3; ++i) {
    const double di = h[i] - std::abs(q[i]);
    if (di < depth) {
      depth = di;
      axis = i;
    }
  }
  Vec3 on_face = q;
  const double side = q[axis] >= 0 ? 1.0 : -1.0;
  on_face[axis] = side * h[axis];
  Vec3 n = Vec3::Zero();
  n[axis] = side;
  return {b.center + R * on_face, R * n, -depth};
}

SurfacePoint query(const Cylinder& c, const Vec3& p) {
  // The cylinder is a rectangle [0, r] x [-l/2, l/2] in (radial, axial) coordinates.
  const Vec3 rel = p - c.center;
  const double z = rel.dot(c.axis);
  const Vec3 radial_vec = rel - z * c.axis;
  const double rho = radial_vec.norm();
  const Vec3 u = rho > 0 ? Vec3(radial_vec / rho) : any_perpendicular(c.axis);
  const double hl = 0.5 * c.length;
  const double rho_c = std::min(rho, c.radius);
  const double z_c = std::clamp(z, -hl, hl);
  const double d_rho = rho - rho_c, d_z = z - z_c;
  const double outside = std::sqrt(d_rho * d_rho + d_z * d_z);  // (std::hypot is slow)
  if (outside > 0) {
    return {c.center + rho_c * u + z_c * c.axis, (d_rho * u + d_z * c.axis) / outside, outside};
  }
  // Inside: the side wall or the nearer cap.
  const double to_side = c.radius - rho;
  const double to_cap = hl - std::abs(z);
  if (to_side <= to_cap) {
    return {c.center + c.radius * u + z * c.axis, u, -to_side};
  }
  const double s = z >= 0 ? 1.0 : -1.0;
  return {c.center + rho * u + s * hl * c.axis, s * c.axis, -to_cap};
}

SurfacePoint query(const Mesh& m, const Vec3& p, int& hint) {
  const mesh::NearestPoint n = m.query->nearest(p, hint);
  hint = n.triangle;
  return {n.point, n.normal, n.distance};
}
template <typename Primitive>
SurfacePoint query(const Primitive& s, const Vec3& p, int& /*hint*/) {
  return query(s, p);
}

// Golden-section search for the least of f on [lo, hi] [segment parameter], down to an
// interval of `tol`; updates `best` with every value it sees.
template <typename F>
void golden_section(const F& f, double lo, double hi, double tol, SegmentDistance& best) {
  auto eval = [&](double s) {
    const double v = f(s);
    if (v < best.distance) best = {v, s};
    return v;
  };
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = eval(x1), f2 = eval(x2);
  while (hi - lo > tol) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - g * (hi - lo), f1 = eval(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + g * (hi - lo), f2 = eval(x2);
    }
  }
}

// The least of f on [0, 1], sampled at `samples` + 1 even points and refined around the least
// sample: exact (to tol) for a convex f, whose least lies between the neighbours of the least
// sample; within half a spacing times f's slope bound otherwise.
template <typename F>
SegmentDistance least_along(const F& f, int samples, double tol) {
  SegmentDistance best{std::numeric_limits<double>::infinity(), 0};
  int at = 0;
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples, v = f(s);
    if (v < best.distance) best = {v, s}, at = i;
  }
  golden_section(f, std::max(0.0, (at - 1.0) / samples), std::min(1.0, (at + 1.0) / samples), tol,
                 best);
  return best;
}

// Stops golden-section searches 1e-7 m along the segment.
double parameter_tolerance(const Vec3& p0, const Vec3& p1) {
  const double length = (p1 - p0).norm();
  return length > 0 ? std::min(1.0, 1e-7 / length) : 1.0;
}

SegmentDistance along(const Wall& w, const Vec3& p0, const Vec3& p1, int& /*hint*/) {
  const double h0 = w.normal.dot(p0 - w.point), h1 = w.normal.dot(p1 - w.point);
  return h0 <= h1 ? SegmentDistance{h0, 0} : SegmentDistance{h1, 1};
}

SegmentDistance along(const Sphere& sp, const Vec3& p0, const Vec3& p1, int& /*hint*/) {
  const Vec3 d = p1 - p0;
  const double dd = d.squaredNorm();
  const double s = dd > 0 ? std::clamp((sp.center - p0).dot(d) / dd, 0.0, 1.0) : 0.0;
  return {(p0 + s * d - sp.center).norm() - sp.radius, s};
}

SegmentDistance along(const Box& b, const Vec3& p0, const Vec3& p1, int& /*hint*/) {
  const math::Mat3 rt = b.rotation.toRotationMatrix().transpose();
  double s = 0;
  const double d2 = mesh::segment_box_distance2(rt * (p0 - b.center), rt * (p1 - b.center),
                                                -b.half_extents, b.half_extents, &s);
  if (d2 > 0) return {std::sqrt(d2), s};
  const Vec3 d = p1 - p0;
  return least_along([&](double t) { return query(b, p0 + t * d).distance; }, 8,
                     parameter_tolerance(p0, p1));
}

SegmentDistance along(const Cylinder& c, const Vec3& p0, const Vec3& p1, int& /*hint*/) {
  const Vec3 d = p1 - p0;
  return least_along([&](double t) { return query(c, p0 + t * d).distance; }, 8,
                     parameter_tolerance(p0, p1));
}

SegmentDistance along(const Mesh& m, const Vec3& p0, const Vec3& p1, int& hint) {
  const mesh::MeshQuery::SegmentNearest n = m.query->nearest_to_segment(p0, p1, hint);
  hint = n.surface.triangle;
  SegmentDistance best{n.surface.distance, n.s};
  if (best.distance > 0 || !m.query->mesh().closed) return best;
  // Inside, or across the surface: the deepest point is wanted, which the nearest is not.
  const Vec3 d = p1 - p0;
  constexpr double kSpacing = 1e-3;  // [m]
  const int samples = std::max(1, static_cast<int>(std::ceil(d.norm() / kSpacing)));
  const SegmentDistance deepest =
      least_along([&](double t) { return query(m, p0 + t * d, hint).distance; }, samples,
                  parameter_tolerance(p0, p1));
  return deepest.distance < best.distance ? deepest : best;
}

}  // namespace

SegmentDistance nearest_surface_to_segment(const Shape& shape, const Vec3& p0, const Vec3& p1,
                                           int& hint) {
  return std::visit([&](const auto& s) { return along(s, p0, p1, hint); }, shape);
}

BoundingSphere bounding_sphere(const Shape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return {b->center, b->half_extents.norm()};
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    return {c->center, std::sqrt(c->radius * c->radius + 0.25 * c->length * c->length)};
  }
  if (const auto* s = std::get_if<Sphere>(&shape)) return {s->center, s->radius};
  if (const auto* m = std::get_if<Mesh>(&shape)) {
    return {m->query->bounding_center(), m->query->bounding_radius()};
  }
  return {Vec3::Zero(), std::numeric_limits<double>::infinity()};
}

SurfacePoint nearest_surface(const Shape& shape, const Vec3& p) {
  int hint = -1;
  return nearest_surface(shape, p, hint);
}

SurfacePoint nearest_surface(const Shape& shape, const Vec3& p, int& hint) {
  return std::visit([&](const auto& s) { return query(s, p, hint); }, shape);
}

}  // namespace snookie::geometry
