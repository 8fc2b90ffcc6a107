// The mutable Data of one run: state, and what each stage of the step computed from it.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/autopilot.h"
#include "control/imu.h"
#include "control/wall_avoidance.h"
#include "flow/flow_model.h"
#include "math/rotation.h"
#include "model/model.h"
#include "sim/self_motion.h"
#include "snookie/outcome.h"

namespace snookie::physics {
class BulletWorld;
}

namespace snookie::sim {

// One recorded row of the trajectory.
struct Sample {
  double t = 0;
  math::Vec3 p_WB, rpy, v_B, w_B;
  math::Quat q_WB;
  Eigen::VectorXd thrust;
  Eigen::VectorXd sensor_speed, sensor_temperature, sensor_voltage, sensor_plane_distance;
  Phase phase = Phase::kCruise;     // avoidance state machine
  Eigen::VectorXd sensor_filtered;  // high-pass filtered voltages (empty without a mission) [V]
};

// A controller in place of the autopilot (and of an open-loop schedule), run by stage 4 at
// Model::mission.control_rate. It receives the time [s], the IMU reading and the sensor voltages
// U [V] of the step, and writes one motor command per thruster into `commands` (held at its
// previous value, zero at first): the fraction of full thrust in [-1, 1] that
// control::command_to_force turns into a force; values outside are clipped.
using ExternalController =
    std::function<void(double t, const control::ImuReading& imu,
                       const Eigen::VectorXd& sensor_voltage, Eigen::VectorXd& commands)>;

struct Data {
  Data();
  ~Data();
  Data(Data&&) noexcept;
  Data& operator=(Data&&) noexcept;

  // State of the body frame B (centre of gravity).
  double t = 0;  // [s]
  long step_count = 0;
  math::Vec3 p_WB = math::Vec3::Zero();  // [m]
  math::Quat q_WB = math::Quat::Identity();
  math::Vec3 v_B = math::Vec3::Zero();  // body-frame velocity V [m/s]
  math::Vec3 w_B = math::Vec3::Zero();  // body-frame angular velocity Ω [rad/s]

  // Stage 1: the nose and the obstacles near it.
  math::Vec3 p_WN = math::Vec3::Zero();    // nose centre N [m]
  math::Vec3 v_WN = math::Vec3::Zero();    // velocity of N, world axes [m/s]
  std::vector<flow::TangentPlane> nearby;  // tangent planes of obstacles within range
  // Per obstacle, the mesh triangle nearest N when it was last queried (-1 before): the warm
  // start of the next query, which moves little between steps. Speed only; answers are the same.
  std::vector<int> surface_hint;
  std::vector<int> candidates;  // scratch: the obstacles an index query returned
  // Per obstacle, the hull axis's last measured distance and where the axis was then: the
  // distance changes no faster than the axis's points move, which bounds it at the next tick.
  struct AxisDistance {
    int hint = -1;  // the nearest mesh triangle, the next query's warm start
    double distance = -std::numeric_limits<double>::infinity();  // [m]; none yet
    math::Vec3 centre = math::Vec3::Zero(), axis = math::Vec3::Zero();
  };
  std::vector<AxisDistance> axis_distance;
  // Stage 6: a lower bound on the hull's clearance [m] and where its axis was then: the steps
  // that cannot reach an obstacle skip the clearance query until the axis has moved that far.
  AxisDistance free_space;
  // Stage 2: flow at the sensors.
  Eigen::VectorXd sensor_speed;           // v_s = (v - V)·s, eq (7) [m/s]
  Eigen::VectorXd sensor_plane_distance;  // to the nearest tangent plane [m]; inf if none
  // Stage 3: thermistors, integrated over the step from the previous step's flow to this one's.
  Eigen::VectorXd sensor_speed_before;  // v_s at the previous step [m/s]
  Eigen::VectorXd sensor_temperature;   // [K]
  Eigen::VectorXd sensor_resistance;    // [Ω]
  Eigen::VectorXd sensor_voltage;       // U = R·I [V]

  // Stage 3, the IMU, keeps the controller's clock.
  long next_control_step = 0;  // step at which the controller runs next
  double tick = 0;             // this step's tick interval [s]; 0 when the controller does not run
  control::ImuReading imu;     // the last reading, taken at the last tick
  // Stage 4: controller.
  control::SetPoints set_points;  // in force now
  size_t next_change = 0;         // first Mission::changes entry not yet applied
  control::AutopilotState autopilot;
  math::Vec6 desired_wrench = math::Vec6::Zero();  // autopilot output, body axes [N, N m]
  control::Rng rng{0};                             // sensor noise
  // Per run, not in the Model: a controller may keep state, and a Model is shared by many runs.
  ExternalController external_controller;  // when set, replaces the autopilot
  Eigen::VectorXd commands;                // its last motor commands [-1, 1]
  // Wall avoidance (§VI).
  // The detector's high-pass filtered input: U, or U - U_pred [V]. Sized by make_data when the
  // mission avoids walls (so that views of it stay valid), empty otherwise.
  Eigen::VectorXd filtered_voltage;
  Eigen::VectorXd last_voltage;  // that input at the previous tick [V]; empty before the first
  Phase phase = Phase::kCruise;
  bool armed = true;             // detection on (off from a turn's end until the re-arm rule)
  double armed_from = 0;         // Rearm::kDelay: detection allowed from this time [s]
  double pending_bearing = 0;    // bearing the manoeuvre turns to [rad]
  bool turn_waits = false;       // the turn back on course waits for the hull to stop
  bool off_course = false;       // steered away from course_bearing by a manoeuvre
  double course_bearing = 0;     // the mission's bearing, which a manoeuvre returns to [rad]
  double turn_end_distance = 0;  // distance_travelled when the last turn ended [m]
  Eigen::VectorXd thrust;        // per-thruster force [N], held between ticks
  SelfMotion self_motion;        // the compensated detector's estimate (sim/self_motion.h)
  // Stage 5: wrench about G in body axes [N, N m] and the resulting accelerations.
  math::Vec6 tau_thrust = math::Vec6::Zero();
  math::Vec6 tau_drag = math::Vec6::Zero();
  math::Vec6 tau_restoring = math::Vec6::Zero();
  math::Vec6 nu_dot = math::Vec6::Zero();  // (V̇, Ω̇) in the body frame

  // How the run goes so far, as users read it (snookie/outcome.h): the collision outcome and
  // first contact (stage 6), the clearance (measured with the controller's ticks), the
  // avoidance events (stage 4), divergence, and path metrics; `time` is left to readers (t).
  Outcome outcome;
  bool done = false;

  // Stage 7: recorded samples.
  std::vector<Sample> trajectory;
  double next_record_time = 0;

  std::unique_ptr<physics::BulletWorld> world;  // collision and rigid-body integration
};

// Data at the model's start state, with its own Bullet world.
Data make_data(const model::Model& model);

}  // namespace snookie::sim
