// flow_model: exact (flow/flow_model.h): the mirror model plus the tabulated exact difference.
#include <algorithm>
#include <cmath>

#include "flow/flow_model.h"
#include "flow/sphere_wall.h"
#include "flow/sphere_wall_table.h"

namespace snookie::flow {
namespace {

// A plane's frame for the tabulated solution: n the wall normal towards the centre, ex along
// the velocity's part parallel to the wall (any direction if there is none), ey = n x ex; the
// velocity's normal and parallel parts; h the centre-to-wall distance over the radius, and the
// table's rows for it.
struct WallFrame {
  math::Vec3 n, ex, ey;
  double normal_speed = 0, parallel_speed = 0, h = 0;
  SphereWallTable::Rows rows{};
};
WallFrame wall_frame(const Nose& nose, const TangentPlane& p, bool tabulated) {
  WallFrame f;
  f.n = p.normal;
  f.h = (nose.center - p.point).dot(p.normal) / nose.radius;
  f.normal_speed = nose.velocity.dot(f.n);
  const math::Vec3 along = nose.velocity - f.normal_speed * f.n;
  f.parallel_speed = along.norm();
  if (f.parallel_speed > 1e-12 * nose.velocity.norm() && f.parallel_speed > 0) {
    f.ex = along / f.parallel_speed;
  } else {
    f.parallel_speed = 0;
    f.ex = f.n.unitOrthogonal();
  }
  f.ey = f.n.cross(f.ex);
  if (tabulated) f.rows = SphereWallTable::instance().rows(f.h);
  return f;
}

// The exact - mirror difference [m/s] at r for the coefficient differences of both motions.
math::Vec3 difference(const WallFrame& f, const SphereWallSolution& normal,
                      const SphereWallSolution& parallel, const Nose& nose, const math::Vec3& r) {
  const math::Vec3 d = (r - nose.center) / nose.radius;
  const math::Vec3 p(d.dot(f.ex), d.dot(f.ey), d.dot(f.n));  // local coordinates
  const math::Vec3 local = f.normal_speed * sphere_wall_velocity(normal, p) +
                           f.parallel_speed * sphere_wall_velocity(parallel, p);
  return local.x() * f.ex + local.y() * f.ey + local.z() * f.n;
}

// The same from the table's interpolated coefficients, for points off the surface.
math::Vec3 difference_off_surface(const WallFrame& f, const Nose& nose, const math::Vec3& r) {
  const double h = std::clamp(f.h, SphereWallTable::kMinH, SphereWallTable::kMaxH);
  SphereWallSolution normal{h, WallMotion::kNormal, {}}, parallel{h, WallMotion::kParallel, {}};
  SphereWallTable::instance().coefficients(h, normal.A, parallel.A);
  return difference(f, normal, parallel, nose, r);
}

// A direct solve's coefficient differences (exact - mirror) at the plane's h.
struct Solved {
  SphereWallSolution normal, parallel;
};
// Clamped to the table's range as the tabulated model is (no solve for a nose at the wall).
Solved solve_difference(const WallFrame& f) {
  const double h = std::max(f.h, SphereWallTable::kMinH);
  return {difference_from_mirror(solve_sphere_wall(h, WallMotion::kNormal)),
          difference_from_mirror(solve_sphere_wall(h, WallMotion::kParallel))};
}

// The difference at r on the surface (|r - N| = a to 1e-6; d = (r - N)/a), from the table; in
// the plane's frame z = cos(t), x = sin(t) cos(phi), y = sin(t) sin(phi).
math::Vec3 difference_on_surface(const SphereWallTable& table, const WallFrame& f,
                                 const math::Vec3& d) {
  const double z = d.dot(f.n), x = d.dot(f.ex), y = d.dot(f.ey);
  const double rho2 = x * x + y * y;  // sin(t)^2
  const double c2 = rho2 > 0 ? x * x / rho2 : 1, s2 = 1 - c2, cs = rho2 > 0 ? x * y / rho2 : 0;
  const SphereWallTable::Surface s = table.surface(f.rows, z);
  // Normal motion: ur r + (ut sin t) t, with sin(t) t = z (x ex + y ey) - sin(t)^2 n.
  const math::Vec3 normal =
      s.ur_normal * d + s.ut_normal * (z * (x * f.ex + y * f.ey) - rho2 * f.n);
  // Parallel: (ur sin t cos phi) r + (ut cos phi) t + (up sin phi) phi, with cos(phi) t =
  // z (cos^2 ex + cos sin ey) - x n and sin(phi) phi = -sin^2 ex + sin cos ey.
  const math::Vec3 parallel = (s.ur_parallel * x) * d +
                              s.ut_parallel * (z * (c2 * f.ex + cs * f.ey) - x * f.n) +
                              s.up_parallel * (cs * f.ey - s2 * f.ex);
  return f.normal_speed * normal + f.parallel_speed * parallel;
}

bool on_surface(const math::Vec3& d) { return std::abs(d.squaredNorm() - 1) < 1e-6; }

}  // namespace

ExactSphereFlow::ExactSphereFlow(bool tabulated) : tabulated_(tabulated) {
  if (tabulated_) SphereWallTable::instance();
}

math::Vec3 ExactSphereFlow::velocity(const Nose& nose, const std::vector<TangentPlane>& planes,
                                     const math::Vec3& r) const {
  // The batch's first row: one set of per-plane work (and, untabulated, one solve a plane).
  PointBatch rows = r.transpose().replicate<kBatch, 1>(), v;
  velocities(nose, planes, rows, v);
  return v.row(0).transpose();
}

void ExactSphereFlow::velocities(const Nose& nose, const std::vector<TangentPlane>& planes,
                                 const PointBatch& r, PointBatch& v) const {
  MirrorSphereFlow().velocities(nose, planes, r, v);
  for (const TangentPlane& p : planes) {
    const WallFrame f = wall_frame(nose, p, tabulated_);
    if (f.h >= SphereWallTable::kMaxH) continue;
    if (!tabulated_) {
      const Solved s = solve_difference(f);  // once for the batch
      for (int i = 0; i < kBatch; ++i)
        v.row(i) += difference(f, s.normal, s.parallel, nose, r.row(i).transpose()).transpose();
      continue;
    }
    const SphereWallTable& table = SphereWallTable::instance();
    for (int i = 0; i < kBatch; ++i) {
      const math::Vec3 ri = r.row(i).transpose();
      const math::Vec3 d = (ri - nose.center) / nose.radius;
      v.row(i) +=
          (on_surface(d) ? difference_on_surface(table, f, d) : difference_off_surface(f, nose, ri))
              .transpose();
    }
  }
}

}  // namespace snookie::flow
