#include "scene_builder.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "control/wall_avoidance.h"
#include "geometry/nearest_surface.h"
#include "mesh/mesh_query.h"
#include "snookie/outcome.h"

namespace snookie::render {
namespace {

using math::Vec3;

const Rgba kHull{236, 200, 60, 255};
const Rgba kGondola{70, 70, 78, 255};
const Rgba kWall{150, 160, 168, 255};
const Rgba kRock{132, 116, 100, 255};
const Rgba kGrid{60, 96, 118, 255};
const Rgba kDetect{255, 220, 0, 255};
const Rgba kStop{250, 250, 250, 255};
const Rgba kContact{230, 30, 30, 255};
const Rgba kTrue{40, 220, 90, 255};

// A bounding sphere small enough to frame (walls and huge obstacles are not).
bool frameable(const geometry::BoundingSphere& b) {
  return std::isfinite(b.radius) && b.radius < 20;
}

double max_speed(const RunRecord& run) {
  double v = 0;
  for (size_t i = 0; i < run.samples(); ++i) v = std::max(v, run.speed(i));
  return std::max(v, 1e-6);
}

void add_obstacle(Scene& s, const geometry::Shape& shape, const Bounds& frame) {
  if (const auto* w = std::get_if<geometry::Wall>(&shape)) {
    // The infinite wall where it crosses the framed region (grown by a metre).
    add_plane_in_box(s, w->point, w->normal, frame.lo - Vec3::Constant(1),
                     frame.hi + Vec3::Constant(1), kWall);
  } else if (const auto* b = std::get_if<geometry::Box>(&shape)) {
    add_box(s, b->center, b->rotation, b->half_extents, kRock);
  } else if (const auto* c = std::get_if<geometry::Cylinder>(&shape)) {
    add_cylinder(s, c->center, c->axis, c->radius, c->length, kRock, 48);
  } else if (const auto* sp = std::get_if<geometry::Sphere>(&shape)) {
    add_sphere(s, sp->center, sp->radius, kRock, 32);
  } else if (const auto* m = std::get_if<geometry::Mesh>(&shape)) {
    add_mesh(s, m->query->mesh(), kRock);
  }
}

}  // namespace

Rgba phase_color(int phase) {
  switch (phase) {
    case 1:
      return {255, 140, 30, 255};  // reverse
    case 2:
      return {230, 80, 230, 255};  // turn
    default:
      return {90, 200, 255, 255};  // cruise
  }
}

const char* phase_label(int phase) {
  // trajectory.csv stores Phase as its number.
  return phase_name(static_cast<Phase>(std::clamp(phase, 0, 2)));
}

Rgba speed_color(double f) {
  // Dark blue -> cyan -> yellow -> red.
  f = std::clamp(f, 0.0, 1.0);
  const Rgba stops[] = {
      {40, 40, 160, 255}, {40, 200, 230, 255}, {250, 230, 40, 255}, {230, 40, 30, 255}};
  const double x = f * 3;
  const int i = std::min(2, static_cast<int>(x));
  return mix(stops[i], stops[i + 1], x - i);
}

Rgba diverging_color(double f) {
  f = std::clamp(f, -1.0, 1.0);
  return f < 0 ? mix({245, 245, 245, 255}, {40, 90, 230, 255}, -f)
               : mix({245, 245, 245, 255}, {230, 40, 40, 255}, f);
}

Bounds run_bounds(const RunRecord& run) {
  Bounds b;
  const double a = run.model.vehicle.params.length / 2;
  for (size_t i = 0; i < run.samples(); ++i) {
    b.add(run.position(i) + Vec3::Constant(a));
    b.add(run.position(i) - Vec3::Constant(a));
  }
  for (const geometry::Obstacle& o : run.model.obstacles) {
    const geometry::BoundingSphere bs = geometry::bounding_sphere(o.shape);
    if (!frameable(bs)) continue;
    // Only obstacles near the path: a far field of rocks should not shrink the view.
    const double reach = (b.centre() - bs.center).norm() - bs.radius;
    if (reach > b.size().norm() + 2) continue;
    b.add(bs.center + Vec3::Constant(bs.radius));
    b.add(bs.center - Vec3::Constant(bs.radius));
  }
  return b;
}

Scene build_static_scene(const RunRecord& run) {
  Scene s;
  const Bounds frame = run_bounds(run);

  // Floor grid one metre below the lowest point, 0.5 m spacing.
  const double z_floor = frame.lo.z() - 0.5;
  const double step = 0.5;
  const double x0 = std::floor((frame.lo.x() - 1) / step) * step,
               x1 = std::ceil((frame.hi.x() + 1) / step) * step;
  const double y0 = std::floor((frame.lo.y() - 1) / step) * step,
               y1 = std::ceil((frame.hi.y() + 1) / step) * step;
  for (double x = x0; x <= x1 + 1e-9; x += step)
    add_line(s, {x, y0, z_floor}, {x, y1, z_floor}, kGrid);
  for (double y = y0; y <= y1 + 1e-9; y += step)
    add_line(s, {x0, y, z_floor}, {x1, y, z_floor}, kGrid);

  for (const geometry::Obstacle& ob : run.model.obstacles) add_obstacle(s, ob.shape, frame);
  // Shared by every frame's copy: a backend uploads it once per video.
  return freeze(std::move(s));
}

Scene build_scene(const RunRecord& run, size_t index, const SceneOptions& options) {
  Scene s = build_static_scene(run);
  add_moment(s, run, index, options);
  return s;
}

void add_moment(Scene& s, const RunRecord& run, size_t index, const SceneOptions& o) {
  index = std::min(index, run.samples() - 1);
  const model::Vehicle& v = run.model.vehicle;
  const double t_now = run.time(index);

  // The path so far.
  const double vmax = max_speed(run);
  for (size_t i = 1; i <= index; ++i) {
    const Rgba c = o.coloring == PathColoring::kPhase ? phase_color(run.phase(i - 1))
                                                      : speed_color(run.speed(i - 1) / vmax);
    add_line(s, run.position(i - 1), run.position(i), c);
  }

  if (o.show_hull) {
    const Vec3 p = run.position(index);
    const math::Quat q = run.orientation(index);
    const Vec3 hull_centre = p + q * v.r_GB;
    add_capsule(s, hull_centre, q, v.params.radius, v.params.length, kHull, 40);
    for (const model::Thruster& t : v.params.thrusters) {
      // A gondola: a short pod along the thrust direction at the thrust point.
      add_cylinder(s, hull_centre + q * t.position, q * t.direction, 0.025, 0.09, kGondola, 16);
    }
    const Vec3 nose = p + q * v.r_GN;
    for (size_t k = 0; k < v.sensors.size(); ++k) {
      const std::string col = "Uhp_" + v.sensors[k].name + "_V";
      const double u = run.trajectory.has(col) ? run.trajectory.column(col)[index] : 0.0;
      const Vec3 at = nose + q * (v.sensors[k].position_N * 1.04);
      add_sphere(s, at, 0.018, diverging_color(u / o.sensor_scale), 8);
    }
  }

  // Events of the avoidance manoeuvre that have happened by now.
  const nlohmann::json& sum = run.summary;
  auto vec = [](const nlohmann::json& a) {
    return Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
  };
  if (sum.contains("avoidance") && sum["avoidance"].contains("events")) {
    for (const nlohmann::json& e : sum["avoidance"]["events"]) {
      if (e.at("time_s").get<double>() > t_now + 1e-9 || e.at("phase") != "reverse") continue;
      // Marker and arrows at the vehicle's position at detection.
      const Vec3 at = vec(e.at("position_m"));
      add_sphere(s, at, 0.035, kDetect, 12);
      if (e.contains("estimated_direction"))
        add_arrow(s, at, vec(e["estimated_direction"]), 0.6, 0.012, kDetect);
      if (e.contains("true_direction"))
        add_arrow(s, at, vec(e["true_direction"]), 0.6, 0.012, kTrue);
    }
    if (sum["avoidance"].contains("stop_point_m") && sum["avoidance"]["stop_point_m"].is_array()) {
      // The stop happens after the detection; show it once the path has passed it.
      const Vec3 stop = vec(sum["avoidance"]["stop_point_m"]);
      double closest = 1e300;
      size_t at = 0;
      for (size_t i = 0; i < run.samples(); ++i) {
        const double d = (run.position(i) - stop).norm();
        if (d < closest) {
          closest = d;
          at = i;
        }
      }
      if (at <= index) add_sphere(s, stop, 0.035, kStop, 12);
    }
  }
  if (sum.contains("first_contact") && sum["first_contact"].is_object()) {
    const nlohmann::json& c = sum["first_contact"];
    if (c.at("time_s").get<double>() <= t_now + 1e-9)
      add_sphere(s, vec(c.at("point_m")), 0.04, kContact, 12);
  }
}

}  // namespace snookie::render
