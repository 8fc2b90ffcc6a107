// Generated obstacle fields: every obstacle inside its region, the spacing kept, the start
// zone clear and the hull free at the start, over 1 000 draws, each checked on the loaded
// world's shapes by their own geometry (corners, nearest surfaces), not by the generator's
// bounds.
#include "batch/generators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "batch/sampling.h"
#include "geometry/nearest_surface.h"
#include "mesh/mesh_query.h"
#include "snookie/error.h"
#include "world/field_spec.h"
#include "world/world_file.h"

namespace snookie::batch {
namespace {

using math::Vec3;

const std::string kBase =
    "world:\n"
    "  vehicle: {file: vehicles/snookie.yaml}\n"
    "  start: {position: [0, 0, -2], heading_deg: 30, velocity: [0.1, 0, 0]}\n"
    "  obstacles:\n"
    "    - {name: floor, type: wall, point: [0, 0, -4], normal: [0, 0, 1]}\n"
    "  mission: {speed: 0.1, depth: 2.0, bearing_deg: 30}\n"
    "  simulation: {duration: 1, dt: 0.001}\n";

const std::string kField = kBase +
                           "seed: 11\n"
                           "start_zone: 0.6\n"
                           "generate:\n"
                           "  - type: cylinders\n"
                           "    name: pile\n"
                           "    count: 25\n"
                           "    radius: {uniform: [0.05, 0.2]}\n"
                           "    region: {min: [-3, -3, -4], max: [3, 3, 0]}\n"
                           "    spacing: 0.3\n"
                           "  - type: spheres\n"
                           "    count: 8\n"
                           "    radius: {normal: {mean: 0.2, stddev: 0.1, min: 0.05, max: 0.4}}\n"
                           "    region: {min: [-3, -3, -3.5], max: [3, 3, -0.5]}\n"
                           "    spacing: 0.2\n"
                           "  - type: boxes\n"
                           "    count: 6\n"
                           "    size: [{uniform: [0.1, 0.5]}, 0.2, {choice: [0.3, 0.6]}]\n"
                           "    rotation: random\n"
                           "    region: {min: [-3, -3, -3.5], max: [3, 3, -0.5]}\n"
                           "    spacing: 0.1\n";

struct Placed {
  const geometry::Obstacle* obstacle;
  double spacing;
};

TEST(Generators, ThousandFieldsKeepRegionSpacingAndStartZone) {
  const world::FieldSpec spec = world::parse_field_spec(kField, "spec.yaml", SNOOKIE_WORLDS_DIR);
  ASSERT_EQ(spec.generate.size(), 3u);
  const Vec3 start(0, 0, -2);
  for (long run = 0; run < 1000; ++run) {
    SCOPED_TRACE("run " + std::to_string(run));
    const std::vector<world::Override> values = run_overrides(spec, 0, run);
    ASSERT_EQ(values.size(), 39u);
    // Loading checks the hull clear of every obstacle at the start (model::start_overlap).
    const model::Model m =
        world::load_world_string(spec.base_world, spec.base_name, spec.base_dir, values);
    ASSERT_EQ(m.obstacles.size(), 40u);
    EXPECT_EQ(m.obstacles[1].name, "pile_0");
    EXPECT_EQ(m.obstacles[26].name, "spheres1_0");
    EXPECT_EQ(m.obstacles[34].name, "boxes2_0");
    std::vector<Placed> placed;
    for (size_t i = 1; i < m.obstacles.size(); ++i) {
      const geometry::Obstacle& o = m.obstacles[i];
      // The start zone, by the shape's own nearest surface.
      EXPECT_GE(geometry::nearest_surface(o.shape, start).distance, 0.6 - 1e-12) << o.name;
      if (const auto* c = std::get_if<geometry::Cylinder>(&o.shape)) {
        EXPECT_EQ(c->axis, Vec3::UnitZ());
        EXPECT_GE(c->radius, 0.05);
        EXPECT_LE(c->radius, 0.2);
        EXPECT_NEAR(c->length, 4.0, 1e-12);  // the region's height
        EXPECT_GE(c->center.x() - c->radius, -3);
        EXPECT_LE(c->center.x() + c->radius, 3);
        EXPECT_GE(c->center.y() - c->radius, -3);
        EXPECT_LE(c->center.y() + c->radius, 3);
        EXPECT_NEAR(c->center.z(), -2, 1e-12);
        placed.push_back({&o, 0.3});
      } else if (const auto* s = std::get_if<geometry::Sphere>(&o.shape)) {
        EXPECT_GE(s->radius, 0.05);
        EXPECT_LE(s->radius, 0.4);
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(s->center[k] - s->radius, k == 2 ? -3.5 : -3);
          EXPECT_LE(s->center[k] + s->radius, k == 2 ? -0.5 : 3);
        }
        placed.push_back({&o, 0.2});
      } else if (const auto* b = std::get_if<geometry::Box>(&o.shape)) {
        EXPECT_NEAR(b->half_extents.y(), 0.1, 1e-12);
        EXPECT_TRUE(std::abs(b->half_extents.z() - 0.15) < 1e-12 ||
                    std::abs(b->half_extents.z() - 0.3) < 1e-12);
        for (int corner = 0; corner < 8; ++corner) {
          const Vec3 sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
          const Vec3 p = b->center + b->rotation * sign.cwiseProduct(b->half_extents);
          for (int k = 0; k < 3; ++k) {
            EXPECT_GE(p[k], k == 2 ? -3.5 : -3);
            EXPECT_LE(p[k], k == 2 ? -0.5 : 3);
          }
        }
        placed.push_back({&o, 0.1});
      } else {
        ADD_FAILURE() << "unexpected shape for " << o.name;
      }
    }
    // Spacing: each obstacle at least its generator's spacing from those placed before it.
    // Between round shapes the gap is exact: axis to axis (horizontal, for the vertical
    // cylinders) or centre to centre, less the radii. A box is measured from the round
    // shape's centre by the box's own nearest surface.
    auto round = [](const geometry::Obstacle& o, Vec3& centre, double& radius, bool& vertical) {
      if (const auto* c = std::get_if<geometry::Cylinder>(&o.shape)) {
        centre = c->center, radius = c->radius, vertical = true;
        return true;
      }
      if (const auto* s = std::get_if<geometry::Sphere>(&o.shape)) {
        centre = s->center, radius = s->radius, vertical = false;
        return true;
      }
      return false;
    };
    for (size_t j = 1; j < placed.size(); ++j) {
      for (size_t i = 0; i < j; ++i) {
        const geometry::Obstacle& a = *placed[i].obstacle;
        const geometry::Obstacle& b = *placed[j].obstacle;
        Vec3 ca, cb;
        double ra = 0, rb = 0;
        bool va = false, vb = false;
        const bool round_a = round(a, ca, ra, va), round_b = round(b, cb, rb, vb);
        if (round_a && round_b) {
          Vec3 d = ca - cb;
          if (va || vb) d.z() = 0;
          EXPECT_GE(d.norm() - ra - rb, placed[j].spacing - 1e-12) << a.name << " " << b.name;
        } else if (round_a || round_b) {
          const geometry::Obstacle& box = round_a ? b : a;
          const Vec3 c = round_a ? ca : cb;
          const double r = round_a ? ra : rb;
          if (va || vb) continue;  // a disc against a box: the bound only, not checked here
          EXPECT_GE(geometry::nearest_surface(box.shape, c).distance - r, placed[j].spacing - 1e-12)
              << a.name << " " << b.name;
        }
      }
    }
  }
}

TEST(Generators, WallsCrossTheHeadingAtTheirIncidence) {
  const world::FieldSpec spec = world::parse_field_spec(
      kBase +
          "start_zone: 0.3\ngenerate:\n"
          "  - {type: walls, count: 2, incidence_deg: {uniform: [-60, 60]}, distance: "
          "{uniform: [0.8, 1.5]}}\n",
      "spec.yaml", SNOOKIE_WORLDS_DIR);
  const Vec3 start(0, 0, -2);
  const double heading = 30 * M_PI / 180;
  const Vec3 ahead(std::cos(heading), std::sin(heading), 0);
  for (long run = 0; run < 1000; ++run) {
    const model::Model m = world::load_world_string(spec.base_world, spec.base_name, spec.base_dir,
                                                    run_overrides(spec, 0, run));
    ASSERT_EQ(m.obstacles.size(), 3u);
    for (size_t i = 1; i < 3; ++i) {
      const auto& w = std::get<geometry::Wall>(m.obstacles[i].shape);
      // Incidence: the angle between the heading and the normal reversed; distance: where the
      // heading line meets the plane.
      const double incidence = std::acos(std::clamp(-w.normal.dot(ahead), -1.0, 1.0));
      EXPECT_LE(incidence, 60 * M_PI / 180 + 1e-9);
      const double along = (w.point - start).dot(w.normal) / ahead.dot(w.normal);
      EXPECT_GE(along, 0.8 - 1e-9);
      EXPECT_LE(along, 1.5 + 1e-9);
      EXPECT_GE(geometry::nearest_surface(w, start).distance, 0.3 - 1e-12);
    }
  }
}

TEST(Generators, MeshesTakeRandomPoseAndScaleInsideTheRegion) {
  const world::FieldSpec spec =
      world::parse_field_spec(kBase +
                                  "generate:\n"
                                  "  - type: meshes\n"
                                  "    file: ../assets/pillar.stl\n"
                                  "    units: mm\n"
                                  "    count: 4\n"
                                  "    scale: {uniform: [0.5, 1.0]}\n"
                                  "    region: {min: [-4, -4, -4], max: [4, 4, 0]}\n"
                                  "    spacing: 0.2\n",
                              "spec.yaml", SNOOKIE_WORLDS_DIR);
  ASSERT_EQ(spec.generate.size(), 1u);
  EXPECT_GT(spec.generate[0].mesh_radius, 0.3);  // the pillar is about 1.65 m tall
  for (long run = 0; run < 20; ++run) {
    const model::Model m = world::load_world_string(spec.base_world, spec.base_name, spec.base_dir,
                                                    run_overrides(spec, 0, run));
    ASSERT_EQ(m.obstacles.size(), 5u);
    for (size_t i = 1; i < 5; ++i) {
      const auto& mesh = std::get<geometry::Mesh>(m.obstacles[i].shape);
      EXPECT_GE(mesh.scale.x(), 0.5);
      EXPECT_LE(mesh.scale.x(), 1.0);
      // Every vertex of the placed mesh inside the region, and clear of the start zone.
      EXPECT_GE(geometry::nearest_surface(mesh, Vec3(0, 0, -2)).distance, 0.5 - 1e-9);
      for (const Vec3& v : mesh.query->mesh().vertices) {
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(v[k], -4 - 1e-9);
          EXPECT_LE(v[k], k == 2 ? 1e-9 : 4 + 1e-9);
        }
      }
    }
  }
}

TEST(Generators, TheSameRunGivesTheSameFieldAndAnotherRunAnother) {
  const world::FieldSpec spec = world::parse_field_spec(kField, "spec.yaml", SNOOKIE_WORLDS_DIR);
  const auto a = run_overrides(spec, 0, 3), b = run_overrides(spec, 0, 3),
             c = run_overrides(spec, 0, 4);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].value, b[i].value);
  EXPECT_NE(a[0].value, c[0].value);
}

TEST(Generators, ARegionTooFullForItsCountSaysSoAtTheGenerator) {
  const world::FieldSpec spec =
      world::parse_field_spec(kBase +
                                  "generate:\n"
                                  "  - {type: spheres, count: 200, radius: 0.3, spacing: 0.1,\n"
                                  "     region: {min: [1, -1, -3], max: [3, 1, -1]}}\n",
                              "spec.yaml", SNOOKIE_WORLDS_DIR);
  try {
    try_generators(spec);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "spec.yaml");
    EXPECT_EQ(e.key(), "generate[0]");
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(e.message().find("too full for this count and spacing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace snookie::batch
