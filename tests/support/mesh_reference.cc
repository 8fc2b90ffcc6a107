#include "tests/support/mesh_reference.h"

#include <limits>

namespace snookie::mesh {
namespace {

using math::Vec3;

const Vec3& corner(const TriangleMesh& m, const std::array<int, 3>& t, int k) {
  return m.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
}

}  // namespace

double smallest_distance2_brute_force(const TriangleMesh& mesh, const Vec3& p, int* triangle) {
  double best2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const double d2 = (p - closest_point_on_triangle(p, corner(mesh, t, 0), corner(mesh, t, 1),
                                                     corner(mesh, t, 2))
                               .point)
                          .squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      if (triangle) *triangle = static_cast<int>(i);
    }
  }
  return best2;
}

NearestPoint nearest_brute_force(const TriangleMesh& mesh, const Vec3& p) {
  NearestPoint r;
  (void)smallest_distance2_brute_force(mesh, p, &r.triangle);
  const auto& t = mesh.triangles[static_cast<std::size_t>(r.triangle)];
  const Vec3 &a = corner(mesh, t, 0), &b = corner(mesh, t, 1), &c = corner(mesh, t, 2);
  r.point = closest_point_on_triangle(p, a, b, c).point;
  const Vec3 diff = p - r.point;
  const double d = diff.norm();
  const Vec3 face = (b - a).cross(c - a).normalized();
  const bool inside = mesh.closed && winding_number(mesh, p) > 0.5;
  r.distance = inside ? -d : d;
  r.normal = d > 0 ? Vec3((inside ? -1.0 : 1.0) / d * diff) : face;
  return r;
}

}  // namespace snookie::mesh
