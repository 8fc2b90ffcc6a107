// A world: the water, the vehicle, its start and the obstacles, loaded from a world file (the
// format of docs/world-format.md) or built in code. A World is a value: copy it to make variants.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "snookie/types.h"

namespace snookie {

// An infinite plane through `point`; `normal` points into the water (need not be unit).
struct Wall {
  Vec3 point{};          // [m]
  Vec3 normal{1, 0, 0};  // [-]
};

// A box of edge lengths `size`, rotated by roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).
struct Box {
  Vec3 center{};       // [m]
  Vec3 size{1, 1, 1};  // edge lengths [m]
  Vec3 rotation{};     // roll, pitch, yaw [rad]
};

// A finite cylinder with flat caps around `axis` (need not be unit) through `center`.
struct Cylinder {
  Vec3 center{};          // [m]
  Vec3 axis{0, 0, 1};     // [-]
  double radius = 0.045;  // [m]
  double length = 1;      // [m]
};

struct Sphere {
  Vec3 center{};      // [m]
  double radius = 1;  // [m]
};

// A triangle mesh from a file (OBJ, STL, PLY, glTF/GLB, OFF), placed as
// p_W = position + R·(scale ∘ (unit·p)) with R = Rz(yaw) Ry(pitch) Rx(roll).
struct Mesh {
  std::string file;         // relative paths start from the current folder
  Vec3 position{};          // [m]
  Vec3 rotation{};          // roll, pitch, yaw [rad]
  Vec3 scale{1, 1, 1};      // per axis [-]
  std::string units = "m";  // of the file's coordinates: m, cm or mm
};

using Shape = std::variant<Wall, Box, Cylinder, Sphere, Mesh>;

struct Obstacle {
  std::string name;
  Shape shape;
};

// Where the run starts.
struct Start {
  Vec3 position{};                          // centre of gravity, world frame [m]
  double roll = 0, pitch = 0, heading = 0;  // [rad]; pitch positive nose down
  Vec3 velocity{};                          // body frame [m/s]
  Vec3 angular_velocity{};                  // body frame [rad/s]
};

// Lamb's added-mass coefficients of the prolate spheroid with semi-axes b = L/2 and a (§V-B).
struct LambCoefficients {
  double eccentricity = 0, alpha0 = 0, beta0 = 0;
  double k1 = 0;       // surge: m11 = k1 ρV
  double k2 = 0;       // sway, heave: m22 = m33 = k2 ρV
  double k_prime = 0;  // pitch, yaw: m55 = m66 = k' ρV (a² + b²)/5
};

// What a test needs to know about the vehicle to predict its motion (paper §II, §V). Mass
// matrices are about the centre of gravity G in body axes, ordered (u, v, w, p, q, r).
struct VehicleInfo {
  std::string name;
  double radius = 0;       // hull and nose radius a [m]
  double length = 0;       // overall length L [m]
  double mass = 0;         // [kg]
  double volume = 0;       // displaced volume of the hull [m³]
  Vec3 nose_center{};      // centre of the nose sphere from the centre of gravity, body [m]
  Vec3 buoyancy_center{};  // centre of buoyancy from the centre of gravity, body [m]
  Mat3 inertia{};          // rigid-body inertia about G [kg m²]
  Mat6 added_mass{};       // M_A (Lamb's coefficients of the spheroid L/2, a) [kg, kg m, kg m²]
  Mat6 virtual_mass{};     // μ = M_RB + M_A, eq (14)
  LambCoefficients lamb;
  double c_forward = 0, c_side = 0;        // drag coefficients c_fd, c_sd, eqs (15)-(16) [-]
  double area_forward = 0, area_side = 0;  // their reference areas [m²]
  std::vector<std::string> thrusters;      // in command order
  std::vector<double> max_thrust;          // per thruster [N]
  std::vector<Wrench> thruster_wrench;     // per thruster: its wrench about G at 1 N [-, m]
  std::vector<std::string> sensors;        // in voltage order
};

// A value set over a world file's: `key` is a key path as error messages print it ("mission.speed",
// "obstacles[1].radius", "vehicle.overrides.mass_kg", "sensors.integrator"), `value` is YAML
// ("0.2", "[1, 0, 0]", "paper"). It goes through the checks a value in the file gets; its
// errors name it as the file: "<override mission.speed=abc>: key 'mission.speed': ...".
struct Override {
  std::string key;
  std::string value;
};

// The autopilot's set points (paper §V-D).
struct SetPoints {
  double speed = 0.1;  // forward speed [m/s]
  double depth = 0;    // [m]
  double bearing = 0;  // heading [rad]
  double pitch = 0;    // [rad]
};

// The world file's `mission`, after defaults.
struct MissionInfo {
  bool autopilot = false;   // a mission is flown (otherwise the open-loop schedule, if any)
  SetPoints set_points;     // initial
  double control_rate = 0;  // [Hz]
  bool avoidance = false;   // wall avoidance (§VI) on
};

class World {
 public:
  // Open water at 20 °C with the built-in Snookie vehicle (worlds/vehicles/snookie.yaml) at rest
  // at the origin, no obstacles, no mission; 10 s at 1 ms steps.
  World();
  ~World();
  World(const World&);
  World& operator=(const World&);
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // A world file and the vehicle file it names, with `overrides` set over the file's values in
  // order. Throws Error (file, line, column, key).
  static World load(const std::string& file, const std::vector<Override>& overrides = {});
  // The same from YAML text; `name` stands for the file in messages, `base_dir` resolves the
  // relative paths in it.
  static World parse(const std::string& yaml, const std::string& name = "<string>",
                     const std::string& base_dir = ".",
                     const std::vector<Override>& overrides = {});

  // Adds an obstacle; names are unique. Throws Error for a duplicate name, a degenerate shape,
  // or a mesh file that cannot be read (meshes go through the world-file loader).
  World& add(const std::string& name, const Shape& shape);
  World& add_wall(const std::string& name, const Vec3& point, const Vec3& normal);
  World& add_box(const std::string& name, const Vec3& center, const Vec3& size,
                 const Vec3& rotation = {});
  World& add_cylinder(const std::string& name, const Vec3& center, const Vec3& axis, double radius,
                      double length);
  World& add_sphere(const std::string& name, const Vec3& center, double radius);
  World& add_mesh(const std::string& name, const Mesh& mesh);
  // Adds one obstacle written as a world file's `obstacles` entry, read by the world-file loader
  // (relative paths from `base_dir`):
  //   world.add_yaml("{name: rock, type: mesh, file: rock.obj, scale: 0.5}", "assets");
  World& add_yaml(const std::string& obstacle, const std::string& base_dir = ".");

  World& set_start(const Start& start);
  // Replaces the vehicle by a vehicle file's. Throws Error.
  World& set_vehicle_file(const std::string& file);

  std::vector<Obstacle> obstacles() const;
  Start start() const;
  VehicleInfo vehicle() const;
  MissionInfo mission() const;
  double duration() const;           // [s]
  double dt() const;                 // physics step [s]
  std::string file() const;          // the world file; empty when built in code
  std::string vehicle_file() const;  // empty for the built-in or an inline vehicle
  // The world as a world file with every value resolved and the vehicle inline; loading it
  // gives the same world.
  std::string resolved_yaml() const;

 private:
  friend struct Access;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snookie
