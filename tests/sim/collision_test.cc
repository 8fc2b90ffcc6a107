// Collision outcome of a run: the hull coasting at constant speed meets an obstacle at the time
// its nose tip covers the gap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "geometry/nearest_surface.h"
#include "math/arrays.h"
#include "mesh/mesh_query.h"
#include "sim/step.h"
#include "tests/support/mesh_reference.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"
#include "world/world_file.h"

namespace snookie::sim {
namespace {

using math::Vec3;

model::Model load(const std::string& yaml) {
  return world::load_world_string(yaml, "<test>", SNOOKIE_WORLDS_DIR);
}

// Snookie's half length L/2 (§II: L = 74 cm): the nose tip is at x = +L/2 from the centre.
constexpr double kHalfLength = 0.37;  // [m]
constexpr double kRadius = 0.125;     // a [m]
constexpr double kSpeed = 0.5;        // coasting speed [m/s]
constexpr double kDt = 0.001;         // [s]

// Drag off and no thrust: a pure surge in an ideal fluid has no Kirchhoff force (Ω = 0 and
// V × μV = 0 for V along the axis), so the hull coasts at exactly kSpeed along world +x from the
// origin. `obstacles` is the YAML list; `extra` goes into the simulation map.
model::Model coasting(const std::string& obstacles, const std::string& extra = "",
                      double duration = 1.5, double dt = kDt) {
  std::ostringstream y;
  y.precision(17);
  y << "vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0}}}\n"
    << "start: {position: [0, 0, 0], velocity: [" << kSpeed << ", 0, 0]}\n"
    << "obstacles:\n"
    << obstacles << "\n"
    << "simulation: {dt: " << dt << ", duration: " << duration << extra << "}\n";
  return load(y.str());
}

// A number as YAML text, to full precision.
std::string num(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

// The contact time is that of the first step that starts with the hull touching: the first
// multiple of dt at or after gap/speed (Bullet's distance is exact to far better than the
// 0.5 mm of one step; 1e-9 s absorbs rounding when gap/speed falls on the grid).
// `slack` [m] allows for surfaces Bullet places differently from the analytic shape.
void expect_contact_time(const Data& d, double gap, double slack = 0) {
  ASSERT_TRUE(d.outcome.first_contact.has_value());
  EXPECT_EQ(d.outcome.result, Result::kCollision);
  const double t_expected = gap / kSpeed;
  EXPECT_GE(d.outcome.first_contact->time, t_expected - 1e-9) << "expected " << t_expected;
  EXPECT_LE(d.outcome.first_contact->time, t_expected + kDt + slack / kSpeed + 1e-9)
      << "expected " << t_expected;
  // Penetration at the first contact is less than one step's travel.
  EXPECT_GE(d.outcome.first_contact->depth, 0);
  EXPECT_LE(d.outcome.first_contact->depth, kSpeed * kDt + 1e-9);
}

TEST(Collision, WallAheadIsHitAtGapOverSpeed) {
  // A decoy far away comes first in the list, so the index and name must be the wall's.
  const double gap = 0.3, x_wall = kHalfLength + gap;
  const model::Model m = coasting(
      "  - {name: far_ball, type: sphere, center: [0, 20, 0], radius: 1}\n"
      "  - {name: front_wall, type: wall, point: [" +
      num(x_wall) + ", 3, -1], normal: [-1, 0, 0]}");
  Data d = make_data(m);
  run(m, d);
  expect_contact_time(d, gap);
  ASSERT_TRUE(d.outcome.first_contact);
  ASSERT_EQ(d.outcome.first_contact->obstacle_index, 1);
  EXPECT_EQ(m.obstacles[static_cast<size_t>(d.outcome.first_contact->obstacle_index)].name,
            "front_wall");
  EXPECT_EQ(d.outcome.first_contact->obstacle, "front_wall");
  // The point is on the wall plane, in front of the nose tip on the hull axis (y = z = 0).
  const Vec3 p = math::from_array(d.outcome.first_contact->point);
  EXPECT_NEAR(p.x(), x_wall, 1e-9);
  EXPECT_NEAR(p.y(), 0, 1e-6);
  EXPECT_NEAR(p.z(), 0, 1e-6);
  // Without stop_on_contact the run goes on to its duration; the wall holds the hull.
  EXPECT_NEAR(d.t, m.sim.duration, 1e-9);
  EXPECT_GT(d.outcome.contact_steps, 1);
  EXPECT_LT(d.p_WB.x() + kHalfLength, x_wall + kSpeed * kDt + 1e-6);
}

TEST(Collision, WallAlongsideAtAClearanceIsNoContact) {
  // The hull's side is at y = -a; the wall 5 mm beyond it. Bullet keeps manifold points ~8 mm
  // before touching; those must not count.
  const model::Model m = coasting("  - {name: side_wall, type: wall, point: [0, " +
                                  num(-(kRadius + 0.005)) + ", 0], normal: [0, 1, 0]}");
  Data d = make_data(m);
  run(m, d);
  EXPECT_EQ(d.outcome.result, Result::kOk);
  EXPECT_FALSE(d.outcome.first_contact.has_value());
  EXPECT_EQ(d.outcome.contact_steps, 0);
  EXPECT_NEAR(d.t, m.sim.duration, 1e-9);
  EXPECT_NEAR(d.p_WB.x(), kSpeed * m.sim.duration, 1e-9);  // nothing slowed the hull
}

TEST(Collision, StopOnContactEndsTheRun) {
  const double gap = 0.2;
  const model::Model m = coasting("  - {name: wall, type: wall, point: [" + num(kHalfLength + gap) +
                                      ", 0, 0], normal: [-1, 0, 0]}",
                                  ", stop_on_contact: true", 10);
  Data d = make_data(m);
  run(m, d);
  expect_contact_time(d, gap);
  ASSERT_TRUE(d.outcome.first_contact);
  EXPECT_TRUE(d.done);
  // The run ends with the step in which the contact was found (it started at the contact time).
  EXPECT_NEAR(d.t, d.outcome.first_contact->time + kDt, 1e-9);
  EXPECT_LT(d.t, 1.0);
  EXPECT_EQ(d.outcome.contact_steps, 1);
}

// With 10 ms steps the free flight is one Runge-Kutta step each, and the steps that could reach
// the wall are cut into Bullet steps of 1 ms: the contact is found within one of those of
// gap/speed, the hull no deeper than one such step's travel, and the wall holds it. A wall
// alongside at 5 mm is still no contact.
TEST(Collision, TenMillisecondStepsMeetTheWallWithinAContactStep) {
  const double gap = 0.3, x_wall = kHalfLength + gap, dt = 0.01, contact_step = 0.001;
  const model::Model m = coasting(
      "  - {name: front_wall, type: wall, point: [" + num(x_wall) + ", 0, 0], normal: [-1, 0, 0]}",
      "", 1.5, dt);
  Data d = make_data(m);
  run(m, d);
  ASSERT_TRUE(d.outcome.first_contact.has_value());
  const double t_expected = gap / kSpeed;
  EXPECT_GE(d.outcome.first_contact->time, t_expected - 1e-9);
  EXPECT_LE(d.outcome.first_contact->time, t_expected + contact_step + 1e-9);
  EXPECT_LE(d.outcome.first_contact->depth, kSpeed * contact_step + 1e-9);
  EXPECT_NEAR(d.t, m.sim.duration, 1e-9);
  EXPECT_LT(d.p_WB.x() + kHalfLength, x_wall + kSpeed * contact_step + 1e-6);

  const model::Model side = coasting("  - {name: side_wall, type: wall, point: [0, " +
                                         num(-(kRadius + 0.005)) + ", 0], normal: [0, 1, 0]}",
                                     "", 1.5, dt);
  Data ds = make_data(side);
  run(side, ds);
  EXPECT_EQ(ds.outcome.result, Result::kOk);
  EXPECT_EQ(ds.outcome.contact_steps, 0);
  EXPECT_NEAR(ds.p_WB.x(), kSpeed * side.sim.duration, 1e-9);
}

struct Ahead {
  const char* what;
  std::string yaml;  // one obstacle entry
  double gap;        // nose tip to the obstacle's surface along the hull axis [m]
  double slack = 0;  // [m], see expect_contact_time
};

TEST(Collision, ObstaclesDeadAheadAreHitAtTheAnalyticTime) {
  // Each centre sits on the hull axis at x_c; the nose tip starts at x = L/2.
  const Ahead cases[] = {
      // A vertical post of radius 0.1: its surface at x_c - 0.1.
      {"cylinder",
       "  - {name: post, type: cylinder, center: [0.9, 0, 0], axis: [0, 0, 1], "
       "radius: 0.1, length: 2}",
       0.9 - 0.1 - kHalfLength},
      // A box 0.2 m thick: its face at x_c - 0.1.
      {"box", "  - {name: block, type: box, center: [0.8, 0, 0], size: [0.2, 1, 1]}",
       0.8 - 0.1 - kHalfLength},
      // A rotated box: 45° about z turns a corner edge towards the nose at x_c - 0.1·√2
      // (Bullet's boxes have no margin, which would round that edge and move it back).
      {"rotated box",
       "  - {name: diamond, type: box, center: [1.0, 0, 0], size: [0.2, 0.2, 1], "
       "rotation_deg: [0, 0, 45]}",
       1.0 - 0.1 * std::sqrt(2.0) - kHalfLength},
      // A sphere of radius 0.3: its surface at x_c - 0.3.
      {"sphere", "  - {name: ball, type: sphere, center: [1.2, 0, 0], radius: 0.3}",
       1.2 - 0.3 - kHalfLength},
  };
  for (const Ahead& c : cases) {
    SCOPED_TRACE(c.what);
    const model::Model m = coasting(c.yaml, ", stop_on_contact: true");
    Data d = make_data(m);
    run(m, d);
    expect_contact_time(d, c.gap, c.slack);
    if (!d.outcome.first_contact) continue;
    EXPECT_EQ(d.outcome.first_contact->obstacle_index, 0);
    // The point is on the obstacle, on the hull axis, at the surface the nose reached.
    EXPECT_NEAR(d.outcome.first_contact->point[0], kHalfLength + c.gap,
                kSpeed * kDt + c.slack + 1e-6);
    EXPECT_NEAR(d.outcome.first_contact->point[1], 0, 1e-3);
    EXPECT_NEAR(d.outcome.first_contact->point[2], 0, 1e-3);
  }
}

// Turning open-loop towards a wall 35 mm from the hull: Bullet's speculative contact stops the
// hull at a gap of ~1e-12 m instead of letting it penetrate. The contact must still be
// reported, at the first step where the hull's clearance, computed here from the pose, is gone.
TEST(Collision, GrazingContactIsReported) {
  const model::Model m = world::load_world_string(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.2, 0, 0]}
simulation: {dt: 0.001, duration: 2}
obstacles:
  - {name: wall, type: wall, point: [0, 0.16, 0], normal: [0, -1, 0]}
schedule:
  - {t: 0, surge: 0.3, yaw: 0.3}
  - {t: 1, surge: 0.3, yaw: -0.6}
)",
                                                  "<test>", SNOOKIE_WORLDS_DIR);
  Data d = make_data(m);
  const double a = m.vehicle.params.radius, half = 0.5 * m.vehicle.params.length - a;
  double touched_at = -1;
  while (!d.done && d.step_count < 2000) {
    const double t = d.t;
    // Clearance of the capsule from the plane y = 0.16: the nearer end of its axis, minus a.
    const math::Vec3 axis = d.q_WB * math::Vec3::UnitX();
    const double clearance = 0.16 - d.p_WB.y() - half * std::abs(axis.y()) - a;
    if (touched_at < 0 && clearance <= 1e-6) touched_at = t;
    step(m, d);
  }
  ASSERT_GT(touched_at, 0) << "the hull never reached the wall";
  ASSERT_TRUE(d.outcome.first_contact.has_value());
  EXPECT_EQ(d.outcome.first_contact->obstacle, "wall");
  // Contacts are found at the start of a step; allow one step either way.
  EXPECT_NEAR(d.outcome.first_contact->time, touched_at, 1.5 * m.sim.dt);
}

// Mesh obstacles: a closed slab mesh and an icosphere dead ahead are hit when the nose covers
// the gap, like the primitives, and the mesh does not throw the hull back: after the first
// contact the hull stays at the surface with no velocity away from it (split impulse with a
// zero penetration threshold; TOOLCHAIN.md §3c measured 0.22 m/s of bounce-back without it).
// The obstacles sit off the grid of the steps (0.5 mm each) so that the first contact is 0.37
// mm deep, as a contact in a run is: one that lands on the surface exactly has no depth to
// push back from, and would pass without split impulse too (it did, at 2e-6 m/s; this one
// bounces back at about 0.07 m/s without it).
TEST(Collision, MeshObstaclesAheadStopTheHullWithoutBounceBack) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "snookie_collision_mesh";
  std::filesystem::create_directories(dir);
  mesh::write_stl(mesh::box_mesh(math::Vec3(0.1, 2, 2)), dir / "slab.stl", /*binary=*/true);
  const double R = 0.3;
  const mesh::TriangleMesh ball = mesh::icosphere(R, 3);
  mesh::write_obj(ball, dir / "ball.obj");
  // The icosphere's surface lies inside the sphere by at most the largest face-plane gap.
  const double tessellation = mesh::sphere_departure(ball, R).gap;
  struct Case {
    const char* what;
    std::string obstacle;
    double gap, slack;
  };
  constexpr double kOffGrid = 0.13e-3;  // [m]
  const Case cases[] = {
      {"slab",
       "  - {name: slab, type: mesh, file: " + (dir / "slab.stl").string() + ", position: [" +
           std::to_string(0.9 + kOffGrid) + ", 0.05, -0.02]}",
       0.9 + kOffGrid - 0.1 - kHalfLength, 0},
      {"icosphere",
       "  - {name: ball, type: mesh, file: " + (dir / "ball.obj").string() + ", position: [" +
           std::to_string(1.1 + kOffGrid) + ", 0, 0]}",
       1.1 + kOffGrid - R - kHalfLength, tessellation},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const model::Model m = coasting(c.obstacle, "", 1.5);
    Data d = make_data(m);
    double worst_back = 0, furthest = -1e9;
    const long steps = std::lround(m.sim.duration / m.sim.dt);
    while (!d.done && d.step_count < steps) {
      step(m, d);
      if (d.outcome.first_contact) {
        worst_back = std::min(worst_back, d.v_B.x());
        furthest = std::max(furthest, d.p_WB.x() + kHalfLength);
      }
    }
    expect_contact_time(d, c.gap, c.slack);
    ASSERT_TRUE(d.outcome.first_contact);
    EXPECT_EQ(d.outcome.first_contact->obstacle_index, 0);
    EXPECT_GT(d.outcome.contact_steps, 100);  // held at the surface for the rest of the run
    EXPECT_GT(worst_back, -1e-3) << "bounce-back velocity [m/s]";
    EXPECT_LT(std::abs(d.v_B.x()), 1e-3);
    // The nose went no further than one step beyond the surface.
    EXPECT_LT(furthest, kHalfLength + c.gap + c.slack + kSpeed * kDt + 1e-6);
  }
  std::filesystem::remove_all(dir);
}

// A 2 cm bar across the hull's top, 6 cm ahead of its centre: between points 12 cm apart along
// the axis, where the clearance was once sampled, and 8 mm or more from the nearest of them.
// The hull at rest 5 mm under it: the run's minimum clearance is those 5 mm. Rising into it at
// 2 cm/s: Bullet stops it there, and the minimum clearance is the contact's (within 1 µm), no
// deeper than Bullet lets it go.
TEST(Collision, MinimumClearanceUnderABarBetweenAxisPointsIsTheGap) {
  const double gap = 0.005;
  for (const double rise : {0.0, 0.02}) {
    SCOPED_TRACE("rising at " + num(rise) + " m/s");
    std::ostringstream y;
    y.precision(17);
    y << "vehicle: {file: vehicles/snookie.yaml, overrides: {drag: {c_forward: 0, c_side: 0}}}\n"
      << "start: {position: [0, 0, 0], velocity: [0, 0, " << rise << "]}\n"
      << "obstacles:\n"
      << "  - {name: bar, type: box, center: [0.06, 0, " << kRadius + gap + 0.01
      << "], size: [0.02, 2, 0.02]}\n"
      << "simulation: {dt: " << kDt << ", duration: 1.0}\n";
    const model::Model m = load(y.str());
    Data d = make_data(m);
    run(m, d);
    if (rise == 0) {
      EXPECT_EQ(d.outcome.result, Result::kOk);
      EXPECT_NEAR(d.outcome.min_clearance, gap, 1e-9);
    } else {
      EXPECT_EQ(d.outcome.result, Result::kCollision);
      EXPECT_GT(d.outcome.contact_steps, 100);
      EXPECT_LT(d.outcome.min_clearance, 1e-6);
      EXPECT_GT(d.outcome.min_clearance, -1e-4);
    }
  }
}

// A seabed of a million triangles (a fractal sheet, tests/support/shapes.h) under the coasting
// hull, placed so that a rise ahead reaches up to it: the first contact comes at the step where
// a brute-force clearance (every nearby triangle, the axis sampled every 0.25 mm) first
// reaches zero, and the floor's nearest surface, as the sensors ask it, is the brute-force
// nearest point of all its triangles.
TEST(Collision, AMillionTriangleSeabedTouchesWhereBruteForceSaysAndIsNearestAsBruteForce) {
  constexpr int kCells = 707;  // 2·707² = 999 698 triangles over 40 m: cells of 5.7 cm
  constexpr double kSize = 40, kDepth = -0.8, kRelief = 0.6;
  // A seed whose rise 1-2.5 m ahead is higher than anything under the start.
  auto height = [&](double x, unsigned long long seed) {
    return mesh::fractal_seabed_height(x, 0, kSize, kDepth, kRelief, seed);
  };
  unsigned long long seed = 1;
  double top = -INFINITY;
  for (;; ++seed) {
    double ahead = -INFINITY, under = -INFINITY;
    for (double x = -0.6; x <= 2.5; x += 0.01) {
      const double h = std::max(
          {height(x, seed), mesh::fractal_seabed_height(x, 0.12, kSize, kDepth, kRelief, seed),
           mesh::fractal_seabed_height(x, -0.12, kSize, kDepth, kRelief, seed)});
      (x < 0.6 ? under : ahead) = std::max(x < 0.6 ? under : ahead, h);
    }
    if (ahead > under + 0.05) {
      top = ahead;
      break;
    }
  }
  auto seabed = std::make_shared<const mesh::TriangleMesh>(
      mesh::fractal_seabed(kCells, kSize, kDepth, kRelief, seed));
  ASSERT_EQ(seabed->triangles.size(), 999698u);
  const double z0 = top + kRadius - 0.02;  // the hull's bottom 2 cm under the rise's top

  model::Model m = coasting("  []", ", stop_on_contact: true", 6);
  m.start.p_WB = Vec3(0, 0, z0);
  geometry::Mesh floor;
  floor.query = std::make_shared<const mesh::MeshQuery>(seabed);
  m.obstacles.push_back({"seabed", floor});
  const model::VehicleParams params = m.vehicle.params;
  model::finalize(m, params);
  Data d = make_data(m);
  run(m, d);
  ASSERT_TRUE(d.outcome.first_contact.has_value());
  EXPECT_EQ(d.outcome.first_contact->obstacle, "seabed");
  const double t = d.outcome.first_contact->time;
  EXPECT_GT(t, 1.0);  // on the rise ahead (at least 1 m from the start), not at the start

  // Brute force: the triangles within 1 m of the hull there, every one tried for axis points
  // every 0.25 mm.
  const double half = kHalfLength - kRadius;
  mesh::TriangleMesh near;
  near.vertices = seabed->vertices;
  for (const auto& tri : seabed->triangles) {
    const Vec3& v = seabed->vertices[static_cast<size_t>(tri[0])];
    if (std::abs(v.x() - kSpeed * t) < 1.0 && std::abs(v.y()) < 1.0) near.triangles.push_back(tri);
  }
  auto clearance_at = [&](double time) {
    double best = INFINITY;
    for (double s = -half; s <= half + 1e-12; s += 0.00025) {
      best = std::min(best, std::sqrt(mesh::smallest_distance2_brute_force(
                                near, Vec3(kSpeed * time + s, 0, z0))));
    }
    return best - kRadius;
  };
  // The contact step starts touching (to the axis sampling's 0.1 mm), the step before does not.
  EXPECT_LT(clearance_at(t), 1e-4) << "t = " << t;
  EXPECT_GT(clearance_at(t - kDt), -1e-4) << "t = " << t;
  EXPECT_GT(clearance_at(t - 20 * kDt), 0) << "t = " << t;  // 1 cm back: clear
  // Where: on the seabed, to Bullet's contact precision.
  EXPECT_LT(std::sqrt(mesh::smallest_distance2_brute_force(
                near, math::from_array(d.outcome.first_contact->point))),
            1e-4);

  // The nearest surface, as stage 1 asks it, for points over the seabed.
  for (int k = 0; k < 12; ++k) {
    const Vec3 p(-15 + 2.7 * k, 9 - 1.6 * k, 0.3 * (k % 4) - 0.5);
    const geometry::SurfacePoint fast = geometry::nearest_surface(floor, p);
    const mesh::NearestPoint slow = mesh::nearest_brute_force(*seabed, p);
    EXPECT_NEAR(fast.distance, slow.distance, 1e-12) << k;
    EXPECT_LT((fast.point - slow.point).norm(), 1e-9) << k;
  }
}

}  // namespace
}  // namespace snookie::sim
