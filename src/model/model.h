// The immutable Model: everything fixed once a world file is loaded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/autopilot.h"
#include "control/imu.h"
#include "control/mixer.h"
#include "control/open_loop.h"
#include "control/wall_avoidance.h"
#include "flow/flow_model.h"
#include "geometry/nearest_surface.h"
#include "geometry/obstacle_index.h"
#include "geometry/obstacles.h"
#include "hydro/hull_motion.h"
#include "math/rotation.h"
#include "model/vehicle.h"
#include "snookie/types.h"

namespace snookie::model {

struct Water {
  double density = 1000;                // ρ [kg/m³]
  double kinematic_viscosity = 1.0e-6;  // ν [m²/s]
  double temperature = 293.15;          // T∞ [K] (world files give °C)
  double gravity = 9.81;                // g [m/s²]
};

// Initial state of the body frame B (at the centre of gravity).
struct StartState {
  math::Vec3 p_WB = math::Vec3::Zero();      // position [m]
  math::Quat q_WB = math::Quat::Identity();  // orientation
  math::Vec3 v_B = math::Vec3::Zero();       // body-frame velocity [m/s]
  math::Vec3 w_B = math::Vec3::Zero();       // body-frame angular velocity [rad/s]
};

// Bounds beyond which a run is stopped as diverged.
struct DivergenceLimits {
  double max_speed = 50;        // [m/s]
  double max_rate = 200;        // [rad/s]
  double max_distance = 1.0e5;  // from the world origin [m]
};

struct SimParams {
  double dt = 1.0e-3;             // physics step [s]
  double duration = 10;           // [s]
  double record_interval = 0.01;  // trajectory sampling [s]; 0 records every step
  bool stop_on_contact = false;   // end the run at the first hull-obstacle contact
  DivergenceLimits limits;
};

// How the lateral line is simulated.
struct SensorSettings {
  SensorIntegrator integrator = SensorIntegrator::kFast;
  double obstacle_range = 1.0;  // obstacles within this distance of the nose surface count [m]
  std::shared_ptr<const flow::FlowModel> flow = std::make_shared<flow::MirrorSphereFlow>();
};

// A set-point change of the mission at time `t`; unset members keep their value.
struct SetPointChange {
  double t = 0;                                        // [s]
  std::optional<double> speed, depth, bearing, pitch;  // [m/s], [m], [rad], [rad]
};

// The closed-loop mission: the autopilot flies these set points (instead of an open-loop
// schedule) at its own rate.
struct Mission {
  bool enabled = false;
  control::SetPoints initial;
  std::vector<SetPointChange> changes;  // sorted by t
  double control_rate = 100;            // [Hz]; the physics step stays m.sim.dt
  control::AvoidanceParams avoidance;   // §VI; on when the mission has an `avoidance` section
  control::ImuNoise imu_noise;          // bias and noise of the IMU channels; exact by default
  std::uint64_t imu_seed = 0;           // seed of the IMU noise (runs are reproducible)
};

// A navigation task's goal: a sphere to enter (the centre of gravity within `radius` of
// `point`), or a plane to cross (the centre of gravity on the side `normal` points to).
struct Goal {
  enum class Kind { kPoint, kPlane };
  Kind kind = Kind::kPoint;
  math::Vec3 point = math::Vec3::Zero();    // [m]
  double radius = 0;                        // kPoint [m]
  math::Vec3 normal = math::Vec3::UnitX();  // kPlane: unit, towards the goal side
};

struct Model {
  std::filesystem::path world_file;  // where it was loaded from (empty when built in code)
  std::filesystem::path vehicle_file;
  Water water;
  Vehicle vehicle;
  Eigen::VectorXd thrust_limits;  // per thruster [N]
  StartState start;
  std::vector<geometry::Obstacle> obstacles;
  std::vector<geometry::BoundingSphere> obstacle_bounds;  // one per obstacle, for culling
  // A tree over obstacle_bounds (finalize builds it for 32 obstacles or more): the stages ask
  // it which obstacles are near; without it (fewer obstacles, or a model whose obstacles
  // changed since), they scan them all.
  std::shared_ptr<const geometry::ObstacleIndex> obstacle_index;
  std::optional<Goal> goal;  // none: no navigation task
  control::Schedule schedule;
  Mission mission;
  control::Mixer mixer;  // pseudo-inverse of the thruster matrix, priority mixing
  SensorSettings sensors;
  SimParams sim;
};

// Fills the derived members (vehicle, limits, mixer, obstacle bounds and their index) from the
// vehicle params, the water and the obstacles.
void finalize(Model& model, const VehicleParams& params);

// The obstacles near p (within `reach` of their bounding spheres; the unbounded always), in
// increasing order, into `out` (cleared): through the index when it is current, else all.
void obstacles_near(const Model& model, const math::Vec3& p, double reach, std::vector<int>& out);
// The same for the segment a-b.
void obstacles_near(const Model& model, const math::Vec3& a, const math::Vec3& b, double reach,
                    std::vector<int>& out);

// The hull's plant (virtual mass, drag, weight and buoyancy) as the motion's ODE takes it: a view
// into the model, valid while it lives.
hydro::HullPlant hull_plant(const Model& model);

}  // namespace snookie::model
