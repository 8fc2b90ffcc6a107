#include "geometry/nearest_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "mesh/mesh_query.h"
#include "mesh/triangle_mesh.h"
#include "tests/support/shapes.h"

namespace snookie::geometry {
namespace {

using math::Vec3;

constexpr double kPi = std::numbers::pi;
// Geometry of ~1 m evaluated in doubles: exact relations hold to ~1e-15 m; 1e-12 m is rounding.
constexpr double kEps = 1e-12;

// The surface sampled densely, and the resolution: every surface point lies within `res` of a
// sample (half the diagonal of the largest grid cell), so the brute-force minimum distance over
// the samples exceeds the true distance by at most `res`, and is never below it.
struct Sampled {
  std::vector<Vec3> points;
  double res = 0;
};

// Two unit vectors completing the unit vector a to a right-handed frame.
void frame_for(const Vec3& a, Vec3& e1, Vec3& e2) {
  const Vec3 t = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  e1 = (t - t.dot(a) * a).normalized();
  e2 = a.cross(e1);
}

// A square patch of the plane, side 2·half, around the point q.
Sampled sample_wall(const Wall& w, double half, double spacing) {
  Sampled s;
  Vec3 e1, e2;
  frame_for(w.normal, e1, e2);
  const int n = static_cast<int>(std::ceil(2 * half / spacing));
  const double d = 2 * half / n;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      s.points.push_back(w.point + (-half + i * d) * e1 + (-half + j * d) * e2);
  s.res = 0.5 * std::hypot(d, d);
  return s;
}

Sampled sample_box(const Box& b, double spacing) {
  Sampled s;
  const math::Mat3 R = b.rotation.toRotationMatrix();
  const Vec3& h = b.half_extents;
  for (int axis = 0; axis < 3; ++axis) {
    const int j = (axis + 1) % 3, k = (axis + 2) % 3;
    const int nj = static_cast<int>(std::ceil(2 * h[j] / spacing));
    const int nk = static_cast<int>(std::ceil(2 * h[k] / spacing));
    const double dj = 2 * h[j] / nj, dk = 2 * h[k] / nk;
    s.res = std::max(s.res, 0.5 * std::hypot(dj, dk));
    for (double side : {-1.0, 1.0})
      for (int a = 0; a <= nj; ++a)
        for (int c = 0; c <= nk; ++c) {
          Vec3 q;
          q[axis] = side * h[axis];
          q[j] = -h[j] + a * dj;
          q[k] = -h[k] + c * dk;
          s.points.push_back(b.center + R * q);
        }
  }
  return s;
}

Sampled sample_cylinder(const Cylinder& c, double spacing) {
  Sampled s;
  Vec3 e1, e2;
  frame_for(c.axis, e1, e2);
  const double hl = 0.5 * c.length;
  const int n_phi = static_cast<int>(std::ceil(2 * kPi * c.radius / spacing));
  const int n_z = static_cast<int>(std::ceil(c.length / spacing));
  const int n_rho = static_cast<int>(std::ceil(c.radius / spacing));
  const double dphi = 2 * kPi / n_phi, dz = c.length / n_z, drho = c.radius / n_rho;
  auto at = [&](double rho, double phi, double z) {
    return Vec3(c.center + rho * (std::cos(phi) * e1 + std::sin(phi) * e2) + z * c.axis);
  };
  for (int i = 0; i < n_phi; ++i)  // side wall, rims included
    for (int k = 0; k <= n_z; ++k) s.points.push_back(at(c.radius, i * dphi, -hl + k * dz));
  for (double z : {-hl, hl}) {  // caps, in rings
    s.points.push_back(at(0, 0, z));
    for (int r = 1; r <= n_rho; ++r)
      for (int i = 0; i < n_phi; ++i) s.points.push_back(at(r * drho, i * dphi, z));
  }
  // Arcs are longer than chords, so arc-length cells bound the gaps from above.
  s.res = std::max(0.5 * std::hypot(c.radius * dphi, dz), 0.5 * std::hypot(drho, c.radius * dphi));
  return s;
}

Sampled sample_sphere(const Sphere& sp, int n_theta) {
  Sampled s;
  const int n_phi = 2 * n_theta;
  const double dtheta = kPi / n_theta, dphi = 2 * kPi / n_phi;
  for (int i = 0; i <= n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double th = i * dtheta, ph = j * dphi;
      s.points.push_back(sp.center + sp.radius * Vec3(std::sin(th) * std::cos(ph),
                                                      std::sin(th) * std::sin(ph), std::cos(th)));
    }
  s.res = 0.5 * sp.radius * std::hypot(dtheta, dphi);
  return s;
}

double brute_distance(const Sampled& s, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& x : s.points) best = std::min(best, (x - p).squaredNorm());
  return std::sqrt(best);
}

// Independent membership tests, from each primitive's definition.
struct Geometry {
  std::function<bool(const Vec3&)> inside;      // strictly inside the solid
  std::function<bool(const Vec3&)> on_surface;  // within kEps of the surface
};

Geometry wall_geometry(const Wall& w) {
  return {[w](const Vec3& p) { return w.normal.dot(p - w.point) < 0; },
          [w](const Vec3& p) { return std::abs(w.normal.dot(p - w.point)) < kEps; }};
}

Geometry box_geometry(const Box& b) {
  auto local = [b](const Vec3& p) { return Vec3(b.rotation.conjugate() * (p - b.center)); };
  return {[b, local](const Vec3& p) {
            return ((local(p).cwiseAbs() - b.half_extents).array() < 0).all();
          },
          [b, local](const Vec3& p) {
            const Vec3 excess =
                local(p).cwiseAbs() - b.half_extents;  // ≤ 0 everywhere, = 0 somewhere
            return excess.maxCoeff() < kEps && excess.maxCoeff() > -kEps;
          }};
}

Geometry cylinder_geometry(const Cylinder& c) {
  auto rz = [c](const Vec3& p) {
    const Vec3 rel = p - c.center;
    const double z = rel.dot(c.axis);
    return std::pair<double, double>((rel - z * c.axis).norm(), std::abs(z));
  };
  const double hl = 0.5 * c.length;
  return {[c, rz, hl](const Vec3& p) {
            const auto [rho, z] = rz(p);
            return rho < c.radius && z < hl;
          },
          [c, rz, hl](const Vec3& p) {
            const auto [rho, z] = rz(p);
            const double excess = std::max(rho - c.radius, z - hl);
            return excess < kEps && excess > -kEps;
          }};
}

Geometry sphere_geometry(const Sphere& s) {
  return {[s](const Vec3& p) { return (p - s.center).norm() < s.radius; },
          [s](const Vec3& p) { return std::abs((p - s.center).norm() - s.radius) < kEps; }};
}

struct Tally {
  int inside = 0, outside = 0;
  double worst_gap = 0;  // largest brute - |distance| seen [m]
};

void check_query(const Shape& shape, const Sampled& samples, const Geometry& g, const Vec3& p,
                 Tally& tally) {
  const SurfacePoint r = nearest_surface(shape, p);
  const std::string where = "p = (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                            std::to_string(p.z()) + ")";
  const bool inside = g.inside(p);
  (inside ? tally.inside : tally.outside)++;
  EXPECT_TRUE(g.on_surface(r.point)) << where;
  EXPECT_NEAR(r.normal.norm(), 1, kEps) << where;
  // The returned point is at the returned distance, with the sign telling inside from outside.
  EXPECT_NEAR((p - r.point).norm(), std::abs(r.distance), kEps) << where;
  if (inside) {
    EXPECT_LT(r.distance, 0) << where;
  }
  if (!inside) {
    EXPECT_GE(r.distance, 0) << where;
  }
  // Against brute force: a surface point cannot beat the true minimum (so brute ≥ |d| up to
  // rounding), and the samples come within `res` of every surface point (so brute ≤ |d| + res).
  const double brute = brute_distance(samples, p);
  EXPECT_GE(brute, std::abs(r.distance) - kEps) << where;
  EXPECT_LE(brute, std::abs(r.distance) + samples.res) << where;
  tally.worst_gap = std::max(tally.worst_gap, brute - std::abs(r.distance));
  // The outward normal: along p - point outside, along point - p inside (the nearest point of a
  // face, edge or rim sees p along its normal). 1e-9 allows for |p - point| down to ~1 mm.
  if (std::abs(r.distance) > 1e-3) {
    const Vec3 towards = (inside ? Vec3(r.point - p) : Vec3(p - r.point)).normalized();
    EXPECT_NEAR((r.normal - towards).norm(), 0, 1e-9) << where;
  }
}

TEST(NearestSurface, Wall) {
  Wall w;
  w.point = Vec3(0.2, -0.1, 0.3);
  w.normal = Vec3(1, -2, 0.5).normalized();
  const Sampled samples = sample_wall(w, 1.5, 0.005);
  const Geometry g = wall_geometry(w);
  Vec3 e1, e2;
  frame_for(w.normal, e1, e2);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> lateral(-1, 1), height(-1, 1);
  Tally tally;
  for (int i = 0; i < 40; ++i) {  // feet of the perpendiculars inside the sampled patch
    const Vec3 p = w.point + lateral(rng) * e1 + lateral(rng) * e2 + height(rng) * w.normal;
    check_query(w, samples, g, p, tally);
  }
  EXPECT_GT(tally.inside, 5);
  EXPECT_GT(tally.outside, 5);
  // Closed form for a plane: the foot of the perpendicular, signed distance n·(p - q).
  const Vec3 p(1, 1, 1);
  const SurfacePoint r = nearest_surface(w, p);
  EXPECT_NEAR(r.distance, w.normal.dot(p - w.point), kEps);
  EXPECT_NEAR((r.point - (p - r.distance * w.normal)).norm(), 0, kEps);
  EXPECT_NEAR((r.normal - w.normal).norm(), 0, kEps);
}

TEST(NearestSurface, RotatedBox) {
  Box b;
  b.center = Vec3(0.5, -0.3, 1.0);
  b.rotation =
      math::quat_from_rpy(math::deg_to_rad(20), math::deg_to_rad(-35), math::deg_to_rad(50));
  b.half_extents = Vec3(0.3, 0.2, 0.15);
  const Sampled samples = sample_box(b, 0.003);
  const Geometry g = box_geometry(b);
  const math::Mat3 R = b.rotation.toRotationMatrix();
  const Vec3& h = b.half_extents;
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  Tally tally;
  for (int i = 0; i < 120; ++i) {  // all around and through the box (box frame, then rotated)
    const Vec3 q(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z());
    check_query(b, samples, g, b.center + R * q, tally);
  }
  // Near edges and corners, outside (nearest point on the edge or corner) and inside (two or
  // three faces almost equally near).
  const std::vector<Vec3> special = {
      {h.x() + 0.01, h.y() + 0.02, 0.3 * h.z()},         // outside an edge
      {-h.x() - 0.03, 0.1 * h.y(), -h.z() - 0.005},      // outside another edge
      {h.x() + 0.01, -h.y() - 0.01, h.z() + 0.01},       // outside a corner
      {-h.x() - 0.2, h.y() + 0.3, -h.z() - 0.1},         // far outside a corner
      {h.x() - 0.010, h.y() - 0.011, h.z() - 0.05},      // inside near an edge
      {-h.x() + 0.02, -h.y() + 0.021, -h.z() + 0.0205},  // inside near a corner
      {h.x() - 1e-4, 0, 0},                              // just inside a face
      {0, h.y() + 1e-4, 0},                              // just outside a face
      {0, 0, 0},                                         // the centre
  };
  for (const Vec3& q : special) check_query(b, samples, g, b.center + R * q, tally);
  EXPECT_GT(tally.inside, 10);
  EXPECT_GT(tally.outside, 10);
  RecordProperty("box_worst_sampling_gap_m", std::to_string(tally.worst_gap));
}

TEST(NearestSurface, ObliqueFiniteCylinderWithCaps) {
  Cylinder c;
  c.center = Vec3(-0.2, 0.4, 0.1);
  c.axis = Vec3(1, 2, 0.5).normalized();
  c.radius = 0.1;
  c.length = 0.5;
  const Sampled samples = sample_cylinder(c, 0.002);
  const Geometry g = cylinder_geometry(c);
  Vec3 e1, e2;
  frame_for(c.axis, e1, e2);
  const double hl = 0.5 * c.length;
  auto at = [&](double rho, double phi, double z) {
    return Vec3(c.center + rho * (std::cos(phi) * e1 + std::sin(phi) * e2) + z * c.axis);
  };
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> rho(0, 1.8 * c.radius), phi(0, 2 * kPi),
      z(-1.6 * hl, 1.6 * hl);
  Tally tally;
  for (int i = 0; i < 150; ++i) check_query(c, samples, g, at(rho(rng), phi(rng), z(rng)), tally);
  const std::vector<Vec3> special = {
      at(c.radius + 0.01, 0.3, hl + 0.02),    // outside the rim: nearest point on the rim
      at(c.radius + 0.05, 2.0, -hl - 0.001),  // outside the other rim
      at(0.5 * c.radius, 1.0, hl + 0.05),     // above a cap
      at(0, 0, -hl - 0.05),                   // on the axis beyond a cap
      at(0.5 * c.radius, 4.0, hl - 0.01),     // inside, near a cap
      at(0.95 * c.radius, 5.0, -hl + 0.004),  // inside, near the rim, the cap nearer
      at(0.97 * c.radius, 5.0, -hl + 0.004),  // inside, near the rim, the side nearer
      at(0, 0, 0.01),                         // on the axis inside: every side point ties
      at(c.radius + 0.03, 1.5, 0),            // outside the side wall
  };
  for (const Vec3& p : special) check_query(c, samples, g, p, tally);
  EXPECT_GT(tally.inside, 10);
  EXPECT_GT(tally.outside, 10);
  // Closed forms: on the axis inside, the side is r away; beyond a cap, the cap's centre.
  EXPECT_NEAR(nearest_surface(c, c.center + 0.01 * c.axis).distance, -c.radius, kEps);
  const SurfacePoint beyond = nearest_surface(c, at(0, 0, -hl - 0.05));
  EXPECT_NEAR((beyond.point - at(0, 0, -hl)).norm(), 0, kEps);
  EXPECT_NEAR((beyond.normal + c.axis).norm(), 0, kEps);
  RecordProperty("cylinder_worst_sampling_gap_m", std::to_string(tally.worst_gap));
}

TEST(NearestSurface, Sphere) {
  Sphere s;
  s.center = Vec3(1, 2, -3);
  s.radius = 0.3;
  const Sampled samples = sample_sphere(s, 300);
  const Geometry g = sphere_geometry(s);
  std::mt19937 rng(24);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> r(0.01, 2 * s.radius);
  Tally tally;
  for (int i = 0; i < 100; ++i) {
    const Vec3 dir = Vec3(n(rng), n(rng), n(rng)).normalized();
    check_query(s, samples, g, s.center + r(rng) * dir, tally);
  }
  EXPECT_GT(tally.inside, 10);
  EXPECT_GT(tally.outside, 10);
  // Closed form: |p - c| - R along the radius.
  const Vec3 p = s.center + Vec3(0.3, -0.4, 0);  // |p - c| = 0.5
  const SurfacePoint q = nearest_surface(s, p);
  EXPECT_NEAR(q.distance, 0.2, kEps);
  EXPECT_NEAR((q.point - (s.center + 0.3 * Vec3(0.6, -0.8, 0))).norm(), 0, kEps);
  // The centre: every surface point ties; the distance is still -R.
  EXPECT_NEAR(nearest_surface(s, s.center).distance, -s.radius, kEps);
}

// The least signed distance along a segment (what the hull's clearance is made of), for every
// kind of shape, at 3 000 segments of the hull's axis length in random places and directions
// around and through each. The signed distance of a convex shape is convex along a line, so a
// ternary search of the point query along the segment (200 rounds) is an independent exact
// reference; the answer must also be no larger than any of 501 even samples of the point
// query (it misses no lower point), and the reported s must give the reported distance. For the
// cube mesh, whose signed distance is the box's, the same holds against the box.
TEST(NearestSurface, LeastDistanceAlongASegmentForEveryShape) {
  Box box;
  box.center = Vec3(0.5, -0.3, 1.0);
  box.rotation = math::quat_from_rpy(0.35, -0.6, 0.9);
  box.half_extents = Vec3(0.3, 0.2, 0.15);
  Cylinder cyl;
  cyl.center = Vec3(-0.2, 0.4, 0.1);
  cyl.axis = Vec3(1, 2, -0.5).normalized();
  cyl.radius = 0.12;
  cyl.length = 0.9;
  Sphere sphere;
  sphere.center = Vec3(0.1, 0.2, -0.3);
  sphere.radius = 0.35;
  Wall wall;
  wall.point = Vec3(0.2, 0.1, 0.0);
  wall.normal = Vec3(0.3, -0.2, 1).normalized();
  Mesh cube;
  {
    mesh::TriangleMesh m = mesh::box_mesh(box.half_extents);
    const math::Mat3 r = box.rotation.toRotationMatrix();
    for (Vec3& v : m.vertices) v = box.center + r * v;
    mesh::classify(m);
    cube.query = std::make_shared<const mesh::MeshQuery>(
        std::make_shared<const mesh::TriangleMesh>(std::move(m)));
  }
  struct Case {
    std::string name;
    Shape shape;
    Shape reference;  // whose point query is the convex reference
    Vec3 centre;
  };
  const std::vector<Case> cases = {{"wall", wall, wall, wall.point},
                                   {"sphere", sphere, sphere, sphere.center},
                                   {"box", box, box, box.center},
                                   {"cylinder", cyl, cyl, cyl.center},
                                   {"cube mesh", cube, box, box.center}};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    int negative = 0, positive = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 mid = c.centre + 0.5 * Vec3(u(rng), u(rng), u(rng));
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Vec3 p0 = mid - 0.245 * dir, p1 = mid + 0.245 * dir;
      auto at = [&](const Shape& shape, double t) {
        return nearest_surface(shape, p0 + t * (p1 - p0)).distance;
      };
      double lo = 0, hi = 1;
      for (int k = 0; k < 200; ++k) {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (at(c.reference, m1) < at(c.reference, m2)) {
          hi = m2;
        } else {
          lo = m1;
        }
      }
      const double want =
          std::min({at(c.reference, 0.5 * (lo + hi)), at(c.reference, 0), at(c.reference, 1)});
      int hint = -1;
      const SegmentDistance got = nearest_surface_to_segment(c.shape, p0, p1, hint);
      // Closed forms are exact; the golden-section searches (cylinder; a box or mesh the segment
      // enters) stop 1e-7 m along the segment, which is at most as far in distance.
      ASSERT_NEAR(got.distance, want, 1e-7) << "segment " << i;
      if (got.distance > 0 && c.name != "cylinder") {
        ASSERT_NEAR(got.distance, want, 1e-12) << "segment " << i;
      }
      ASSERT_NEAR(at(c.shape, got.s), got.distance, 1e-9) << "segment " << i;
      for (int k = 0; k <= 500; ++k)
        ASSERT_LE(got.distance, at(c.shape, k / 500.0) + 1e-12) << "segment " << i;
      (got.distance < 0 ? negative : positive)++;
    }
    EXPECT_GT(negative, 200);  // segments entering the shape
    EXPECT_GT(positive, 200);
  }
}

}  // namespace
}  // namespace snookie::geometry
