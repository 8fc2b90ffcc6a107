#include "scene.h"

#include <algorithm>
#include <cmath>

#include "canvas.h"

namespace snookie::render {
namespace {

using math::Vec3;

SceneVertex vertex(const Vec3& p, const Vec3& n, Rgba c) {
  return {{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
          {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
          c};
}

// A triangle of a closed surface, counter-clockwise seen from outside.
void add_smooth(Scene& s, const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb,
                const Vec3& c, const Vec3& nc, Rgba color) {
  s.triangles.insert(s.triangles.end(),
                     {vertex(a, na, color), vertex(b, nb, color), vertex(c, nc, color)});
}

// A triangle of an open surface, seen from both sides.
void add_open(Scene& s, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n, Rgba color) {
  s.open_triangles.insert(s.open_triangles.end(),
                          {vertex(a, n, color), vertex(b, n, color), vertex(c, n, color)});
}

// Two unit vectors completing `axis` to a right-handed frame.
void basis(const Vec3& axis, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = axis.cross(helper).normalized();
  v = axis.cross(u);
}

}  // namespace

void add_triangle(Scene& s, const Vec3& a, const Vec3& b, const Vec3& c, Rgba color) {
  Vec3 n = (b - a).cross(c - a);
  n = n.norm() > 0 ? n.normalized() : Vec3::UnitZ();
  add_open(s, a, b, c, n, color);
}

Scene freeze(Scene s) {
  Scene frozen;
  frozen.line_width_px = s.line_width_px;
  frozen.background = s.background;
  frozen.fog = s.fog;
  frozen.lines_on_top = s.lines_on_top;
  frozen.base = std::make_shared<const Scene>(std::move(s));
  return frozen;
}

void add_sphere(Scene& s, const Vec3& centre, double radius, Rgba color, int rings) {
  const int segs = 2 * rings;
  const auto base = static_cast<std::uint32_t>(s.indexed_vertices.size());
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j <= segs; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
      const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      s.indexed_vertices.push_back(vertex(centre + radius * n, n, color));
    }
  }
  auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (segs + 1) + j); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segs; ++j) {
      if (i > 0) s.indices.insert(s.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i < rings - 1)
        s.indices.insert(s.indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
}

void add_box(Scene& s, const Vec3& centre, const math::Quat& rotation, const Vec3& half,
             Rgba color) {
  const math::Mat3 R = rotation.toRotationMatrix();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const Vec3 n = sign * R.col(axis);
      const Vec3 u = R.col((axis + 1) % 3) * half[(axis + 1) % 3];
      const Vec3 v = R.col((axis + 2) % 3) * half[(axis + 2) % 3];
      const Vec3 c = centre + n * half[axis];
      const Vec3 p00 = c - u - v, p10 = c + u - v, p11 = c + u + v, p01 = c - u + v;
      if (sign > 0) {
        add_smooth(s, p00, n, p10, n, p11, n, color);
        add_smooth(s, p00, n, p11, n, p01, n, color);
      } else {
        add_smooth(s, p00, n, p11, n, p10, n, color);
        add_smooth(s, p00, n, p01, n, p11, n, color);
      }
    }
  }
}

void add_cylinder(Scene& s, const Vec3& centre, const Vec3& axis_in, double radius, double length,
                  Rgba color, int sides) {
  const Vec3 axis = axis_in.normalized();
  Vec3 u, v;
  basis(axis, u, v);
  const Vec3 top = centre + axis * (length / 2), bottom = centre - axis * (length / 2);
  for (int j = 0; j < sides; ++j) {
    const double a0 = 2 * M_PI * j / sides, a1 = 2 * M_PI * (j + 1) / sides;
    const Vec3 n0 = std::cos(a0) * u + std::sin(a0) * v, n1 = std::cos(a1) * u + std::sin(a1) * v;
    add_smooth(s, bottom + radius * n0, n0, bottom + radius * n1, n1, top + radius * n1, n1, color);
    add_smooth(s, bottom + radius * n0, n0, top + radius * n1, n1, top + radius * n0, n0, color);
    add_smooth(s, top, axis, top + radius * n0, axis, top + radius * n1, axis, color);
    add_smooth(s, bottom, -axis, bottom + radius * n1, -axis, bottom + radius * n0, -axis, color);
  }
}

void add_capsule(Scene& s, const Vec3& centre, const math::Quat& rotation, double radius,
                 double length, Rgba color, int sides) {
  const math::Mat3 R = rotation.toRotationMatrix();
  const Vec3 axis = R.col(0), u = R.col(1), v = R.col(2);
  const double half = std::max(0.0, length / 2 - radius);
  const int rings = sides / 4;
  // Profile: angle from +axis; hemisphere at +axis, cylinder, hemisphere at -axis.
  auto point = [&](int ring, int j, Vec3& n) {
    const double ph = 2 * M_PI * j / sides;
    const Vec3 radial = std::cos(ph) * u + std::sin(ph) * v;
    double th;
    double offset;
    if (ring <= rings) {
      th = M_PI / 2 * ring / rings;
      offset = half;
    } else {
      th = M_PI / 2 * (1 + static_cast<double>(ring - rings - 1) / rings);
      offset = -half;
    }
    n = std::cos(th) * axis + std::sin(th) * radial;
    return Vec3(centre + offset * axis + radius * n);
  };
  for (int ring = 0; ring < 2 * rings + 1; ++ring) {
    for (int j = 0; j < sides; ++j) {
      Vec3 na, nb, nc, nd;
      const Vec3 a = point(ring, j, na), b = point(ring + 1, j, nb), c = point(ring + 1, j + 1, nc),
                 d = point(ring, j + 1, nd);
      // Rings run from the +axis pole to the -axis pole, j around the axis: (a, b, d) turns
      // counter-clockwise seen from outside.
      if (ring > 0) add_smooth(s, a, na, b, nb, d, nd, color);
      if (ring < 2 * rings) add_smooth(s, b, nb, c, nc, d, nd, color);
    }
  }
}

void add_plane_patch(Scene& s, const Vec3& point, const Vec3& normal_in, double half_size,
                     Rgba color) {
  const Vec3 n = normal_in.normalized();
  Vec3 u, v;
  basis(n, u, v);
  u *= half_size;
  v *= half_size;
  add_open(s, point - u - v, point + u - v, point + u + v, n, color);
  add_open(s, point - u - v, point + u + v, point - u + v, n, color);
}

void add_plane_in_box(Scene& s, const Vec3& point, const Vec3& normal_in, const Vec3& lo,
                      const Vec3& hi, Rgba color) {
  const Vec3 n = normal_in.normalized();
  // Where the plane crosses the twelve edges of the box.
  std::vector<Vec3> hits;
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 4; ++k) {
      Vec3 a = lo;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      a[u] = (k & 1) ? hi[u] : lo[u];
      a[v] = (k & 2) ? hi[v] : lo[v];
      Vec3 b = a;
      b[axis] = hi[axis];
      const double da = n.dot(a - point), db = n.dot(b - point);
      if ((da < 0) == (db < 0) || da == db) continue;
      hits.push_back(a + (b - a) * (da / (da - db)));
    }
  }
  if (hits.size() < 3) return;
  Vec3 c = Vec3::Zero();
  for (const Vec3& h : hits) c += h;
  c /= static_cast<double>(hits.size());
  Vec3 u, v;
  basis(n, u, v);
  std::sort(hits.begin(), hits.end(), [&](const Vec3& a, const Vec3& b) {
    return std::atan2((a - c).dot(v), (a - c).dot(u)) < std::atan2((b - c).dot(v), (b - c).dot(u));
  });
  // Filled, and outlined so that an edge-on view (a vertical wall from above) still shows it.
  const Rgba edge = mix(color, {0, 0, 0, 255}, 0.45);
  for (size_t i = 0; i < hits.size(); ++i) {
    add_open(s, c, hits[i], hits[(i + 1) % hits.size()], n, color);
    add_line(s, hits[i], hits[(i + 1) % hits.size()], edge);
  }
}

void add_arrow(Scene& s, const Vec3& from, const Vec3& direction, double length, double radius,
               Rgba color) {
  if (!(direction.norm() > 0) || !(length > 0)) return;
  const Vec3 d = direction.normalized();
  const double head = std::min(length * 0.35, 6 * radius);
  add_cylinder(s, from + d * (length - head) / 2, d, radius, length - head, color, 16);
  // Cone.
  Vec3 u, v;
  basis(d, u, v);
  const Vec3 base = from + d * (length - head), tip = from + d * length;
  const int sides = 16;
  for (int j = 0; j < sides; ++j) {
    const double a0 = 2 * M_PI * j / sides, a1 = 2 * M_PI * (j + 1) / sides;
    const Vec3 r0 = std::cos(a0) * u + std::sin(a0) * v, r1 = std::cos(a1) * u + std::sin(a1) * v;
    const double slope = 2.5 * radius / head;
    const Vec3 n0 = (r0 + slope * d).normalized(), n1 = (r1 + slope * d).normalized();
    add_smooth(s, base + 2.5 * radius * r0, n0, base + 2.5 * radius * r1, n1, tip,
               (n0 + n1).normalized(), color);
    add_smooth(s, base, -d, base + 2.5 * radius * r1, -d, base + 2.5 * radius * r0, -d, color);
  }
}

void add_mesh(Scene& s, const mesh::TriangleMesh& m, Rgba color) {
  std::vector<Vec3> normals(m.vertices.size(), Vec3::Zero());
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    for (int k : t) normals[static_cast<size_t>(k)] += n;
  }
  const auto base = static_cast<std::uint32_t>(s.indexed_vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Vec3 n = normals[i].norm() > 0 ? Vec3(normals[i].normalized()) : Vec3(Vec3::UnitZ());
    s.indexed_vertices.push_back(vertex(m.vertices[i], n, color));
  }
  std::vector<std::uint32_t>& indices = m.closed ? s.indices : s.open_indices;
  indices.reserve(indices.size() + 3 * m.triangles.size());
  for (const auto& t : m.triangles) {
    for (int k : t) indices.push_back(base + static_cast<std::uint32_t>(k));
  }
}

void add_line(Scene& s, const Vec3& a, const Vec3& b, Rgba color) {
  add_line(s, a, b, color, color);
}

void add_line(Scene& s, const Vec3& a, const Vec3& b, Rgba ca, Rgba cb) {
  s.lines.push_back(
      {{static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())}, ca});
  s.lines.push_back(
      {{static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z())}, cb});
}

}  // namespace snookie::render
