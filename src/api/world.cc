#include "snookie/world.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "api/access.h"
#include "api/default_vehicle.h"
#include "geometry/shape_check.h"
#include "math/arrays.h"
#include "snookie/error.h"
#include "world/world_file.h"

namespace snookie {

struct World::Impl {
  model::Model model;
};

namespace {

// `text` with every line but the first indented by `spaces`.
std::string indent_continuation(const std::string& text, int spaces) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '\n') out.append(static_cast<size_t>(spaces), ' ');
  }
  return out;
}

// A world file's text around the built-in vehicle: the loader checks what is added to it.
std::string with_default_vehicle(const std::string& rest) {
  return rest + "vehicle:\n  definition:\n    " + indent_continuation(api::kDefaultVehicleYaml, 4) +
         "\n";
}

model::Model load_text(const std::string& yaml, const std::string& name,
                       const std::string& base_dir) {
  return world::load_world_string(yaml, name, base_dir);
}

const model::Model& default_model() {
  static const model::Model m = load_text(with_default_vehicle(""), "<built-in world>", ".");
  return m;
}

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The simulator's shape for a public one, checked as the world-file loader checks it.
geometry::Shape to_internal(const Shape& shape, const std::string& key) {
  geometry::Shape out;
  if (const Wall* w = std::get_if<Wall>(&shape)) {
    out = geometry::Wall{math::from_array(w->point), math::from_array(w->normal)};
  } else if (const Box* b = std::get_if<Box>(&shape)) {
    geometry::Box box;
    box.center = math::from_array(b->center);
    box.half_extents = 0.5 * math::from_array(b->size);
    box.rotation = math::quat_from_rpy(b->rotation[0], b->rotation[1], b->rotation[2]);
    out = box;
  } else if (const Cylinder* c = std::get_if<Cylinder>(&shape)) {
    out = geometry::Cylinder{math::from_array(c->center), math::from_array(c->axis), c->radius,
                             c->length};
  } else if (const Sphere* s = std::get_if<Sphere>(&shape)) {
    out = geometry::Sphere{math::from_array(s->center), s->radius};
  } else {
    throw Error("<world>", 0, 0, key + ".type", "expected a wall, box, cylinder or sphere");
  }
  if (const auto problem = geometry::check_shape(out)) {
    throw Error("<world>", 0, 0, key + "." + problem->field, problem->expected);
  }
  return geometry::normalized(std::move(out));
}

// YAML scalars that read back exactly.
using world::yaml_number;
std::string yaml_vec(const Vec3& v) {
  // Appended piecewise: gcc 12 at -O3 warns falsely on "literal" + std::string (GCC PR 105329).
  std::string s = "[";
  ((((s += yaml_number(v[0])) += ", ") += yaml_number(v[1])) += ", ") += yaml_number(v[2]);
  return s += "]";
}
std::string yaml_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// A mesh as a world file's obstacle entry, for the loader.
std::string mesh_entry(const std::string& name, const Mesh& m) {
  const double to_deg = 180.0 / M_PI;
  return "{name: " + yaml_string(name) + ", type: mesh, file: " + yaml_string(m.file) +
         ", units: " + yaml_string(m.units) + ", scale: " + yaml_vec(m.scale) +
         ", position: " + yaml_vec(m.position) + ", rotation_deg: " +
         yaml_vec({m.rotation[0] * to_deg, m.rotation[1] * to_deg, m.rotation[2] * to_deg}) + "}";
}

// Exhaustive: a new obstacle type in the simulator does not compile until the API has it.
struct ToPublic {
  Shape operator()(const geometry::Wall& w) const {
    return Wall{math::to_array(w.point), math::to_array(w.normal)};
  }
  Shape operator()(const geometry::Box& b) const {
    return Box{math::to_array(b.center), math::to_array(2 * b.half_extents),
               math::to_array(math::rpy_from_quat(b.rotation))};
  }
  Shape operator()(const geometry::Cylinder& c) const {
    return Cylinder{math::to_array(c.center), math::to_array(c.axis), c.radius, c.length};
  }
  Shape operator()(const geometry::Sphere& s) const {
    return Sphere{math::to_array(s.center), s.radius};
  }
  Shape operator()(const geometry::Mesh& m) const {
    return Mesh{m.file, math::to_array(m.position), math::to_array(math::rpy_from_quat(m.rotation)),
                math::to_array(m.scale), m.units};
  }
};

Shape to_public(const geometry::Shape& shape) { return std::visit(ToPublic{}, shape); }

void add_obstacle(model::Model& m, geometry::Obstacle o, const std::string& file, int line,
                  int column) {
  for (const geometry::Obstacle& other : m.obstacles) {
    if (other.name == o.name) {
      throw Error(file, line, column, "obstacles[" + std::to_string(m.obstacles.size()) + "].name",
                  "duplicate obstacle name '" + o.name + "'");
    }
  }
  m.obstacles.push_back(std::move(o));
  m.obstacle_bounds.push_back(geometry::bounding_sphere(m.obstacles.back().shape));
}

}  // namespace

World::World() : impl_(std::make_unique<Impl>(Impl{default_model()})) {}
World::~World() = default;
World::World(const World& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
World& World::operator=(const World& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

namespace {

std::vector<world::Override> internal_overrides(const std::vector<Override>& overrides) {
  std::vector<world::Override> out;
  for (const Override& o : overrides) out.push_back({o.key, o.value});
  return out;
}

}  // namespace

World World::load(const std::string& file, const std::vector<Override>& overrides) {
  World w;
  w.impl_->model = world::load_world(file, internal_overrides(overrides));
  return w;
}

World World::parse(const std::string& yaml, const std::string& name, const std::string& base_dir,
                   const std::vector<Override>& overrides) {
  World w;
  w.impl_->model = world::load_world_string(yaml, name, base_dir, internal_overrides(overrides));
  return w;
}

World& World::add(const std::string& name, const Shape& shape) {
  const std::string key = "obstacles[" + std::to_string(impl_->model.obstacles.size()) + "]";
  if (name.empty()) throw Error("<world>", 0, 0, key + ".name", "expected a non-empty name");
  if (const Mesh* mesh = std::get_if<Mesh>(&shape)) return add_yaml(mesh_entry(name, *mesh));
  add_obstacle(impl_->model, geometry::Obstacle{name, to_internal(shape, key)}, "<world>", 0, 0);
  return *this;
}

World& World::add_wall(const std::string& name, const Vec3& point, const Vec3& normal) {
  return add(name, Wall{point, normal});
}
World& World::add_box(const std::string& name, const Vec3& center, const Vec3& size,
                      const Vec3& rotation) {
  return add(name, Box{center, size, rotation});
}
World& World::add_cylinder(const std::string& name, const Vec3& center, const Vec3& axis,
                           double radius, double length) {
  return add(name, Cylinder{center, axis, radius, length});
}
World& World::add_sphere(const std::string& name, const Vec3& center, double radius) {
  return add(name, Sphere{center, radius});
}

World& World::add_mesh(const std::string& name, const Mesh& mesh) { return add(name, mesh); }

World& World::add_yaml(const std::string& obstacle, const std::string& base_dir) {
  // The entry becomes the obstacle list of a world around the built-in vehicle, so that the
  // loader reads it with every check a world file gets (messages count the entry from line 2).
  const std::string name = "<obstacle>";
  const model::Model m =
      load_text(with_default_vehicle("obstacles:\n  - " + indent_continuation(obstacle, 4) + "\n"),
                name, base_dir);
  if (m.obstacles.size() != 1) throw Error(name, 0, 0, "obstacles", "expected one obstacle");
  add_obstacle(impl_->model, m.obstacles.front(), name, 1, 0);
  return *this;
}

World& World::set_start(const Start& s) {
  model::StartState& st = impl_->model.start;
  for (const Vec3* v : {&s.position, &s.velocity, &s.angular_velocity}) {
    if (!finite(*v)) throw Error("<world>", 0, 0, "start", "expected finite numbers");
  }
  if (!std::isfinite(s.roll) || !std::isfinite(s.pitch) || !std::isfinite(s.heading)) {
    throw Error("<world>", 0, 0, "start", "expected finite angles");
  }
  st.p_WB = math::from_array(s.position);
  st.q_WB = math::quat_from_rpy(s.roll, s.pitch, s.heading);
  st.v_B = math::from_array(s.velocity);
  st.w_B = math::from_array(s.angular_velocity);
  return *this;
}

World& World::set_vehicle_file(const std::string& file) {
  model::Model& m = impl_->model;
  try {
    const model::VehicleParams params = world::load_vehicle(file);
    model::finalize(m, params);
    m.vehicle_file = file;
  } catch (const std::invalid_argument& e) {
    throw Error(file, 0, 0, "", e.what());
  }
  return *this;
}

std::vector<Obstacle> World::obstacles() const {
  std::vector<Obstacle> out;
  for (const geometry::Obstacle& o : impl_->model.obstacles) {
    out.push_back({o.name, to_public(o.shape)});
  }
  return out;
}

Start World::start() const {
  const model::StartState& st = impl_->model.start;
  const math::Vec3 rpy = math::rpy_from_quat(st.q_WB);
  return Start{math::to_array(st.p_WB), rpy.x(), rpy.y(), rpy.z(), math::to_array(st.v_B),
               math::to_array(st.w_B)};
}

VehicleInfo World::vehicle() const {
  const model::Vehicle& v = impl_->model.vehicle;
  VehicleInfo info;
  info.name = v.params.name;
  info.radius = v.params.radius;
  info.length = v.params.length;
  info.mass = v.mass;
  info.volume = v.volume;
  info.nose_center = math::to_array(v.r_GN);
  info.buoyancy_center = math::to_array(v.r_GB);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) info.inertia[i][j] = v.inertia(i, j);
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      info.added_mass[i][j] = v.added_mass(i, j);
      info.virtual_mass[i][j] = v.mu(i, j);
    }
  }
  info.lamb = LambCoefficients{v.lamb.eccentricity, v.lamb.alpha0, v.lamb.beta0,
                               v.lamb.k1,           v.lamb.k2,     v.lamb.k_prime};
  info.c_forward = v.drag.c_forward;
  info.c_side = v.drag.c_side;
  info.area_forward = v.drag.area_forward;
  info.area_side = v.drag.area_side;
  for (size_t k = 0; k < v.params.thrusters.size(); ++k) {
    info.thrusters.push_back(v.params.thrusters[k].name);
    info.max_thrust.push_back(v.params.thrusters[k].max_force);
    Wrench w{};
    for (int i = 0; i < 6; ++i)
      w[static_cast<size_t>(i)] = v.thruster_matrix(i, static_cast<Eigen::Index>(k));
    info.thruster_wrench.push_back(w);
  }
  for (const model::Sensor& s : v.sensors) info.sensors.push_back(s.name);
  return info;
}

MissionInfo World::mission() const {
  const model::Mission& m = impl_->model.mission;
  return MissionInfo{
      m.enabled, SetPoints{m.initial.speed, m.initial.depth, m.initial.bearing, m.initial.pitch},
      m.control_rate, m.avoidance.enabled};
}

double World::duration() const { return impl_->model.sim.duration; }
double World::dt() const { return impl_->model.sim.dt; }
std::string World::file() const { return impl_->model.world_file.string(); }
std::string World::vehicle_file() const { return impl_->model.vehicle_file.string(); }
std::string World::resolved_yaml() const { return world::resolved_world_yaml(impl_->model); }

model::Model& Access::model(World& w) { return w.impl_->model; }
const model::Model& Access::model(const World& w) { return w.impl_->model; }

}  // namespace snookie
