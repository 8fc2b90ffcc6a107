// Stage 4: the controller: the autopilot with wall avoidance (§VI), an external controller, or
// the open-loop schedule.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "control/mixer.h"
#include "control/open_loop.h"
#include "hydro/drag.h"
#include "math/arrays.h"
#include "sim/stages.h"
#include "sim/wall_direction.h"

namespace snookie::sim {

namespace {

void record_event(Data& d, Phase phase) {
  AvoidanceEvent e;
  e.time = d.t;
  e.phase = phase;
  e.position = math::to_array(d.p_WB);
  d.outcome.events.push_back(e);
  d.phase = phase;
}

// Rearm::kSettled: the cruise after a turn has settled: the body velocity (the "translational
// data" the speed loop reads) at the speed set point, the bearing and yaw rate (IMU) steady. The
// paper's detector also needs the sideslip gone, whose slow decay drifts its voltages; the
// compensated one predicts it.
bool settled(const control::AvoidanceParams& p, const Data& d) {
  math::Vec3 off = d.v_B - math::Vec3(d.set_points.speed, 0, 0);
  if (p.detector == control::Detector::kCompensated) off.y() = 0;
  return off.norm() < p.settle_speed_tolerance &&
         std::abs(control::heading_error(d.set_points.bearing, d.imu.yaw)) < p.bearing_tolerance &&
         std::abs(d.imu.r) < p.rate_tolerance;
}

// §VI: filter, detect, estimate, and steer the manoeuvre by set points. Returns true while
// the motors run full reverse.
bool avoid_walls(const model::Model& m, Data& d, double tick) {
  const control::AvoidanceParams& p = m.mission.avoidance;
  // The detector's input: the voltages, or what the vehicle's own motion does not explain.
  const bool compensated = p.detector == control::Detector::kCompensated;
  if (compensated) estimate_self_motion(m, d);
  const Eigen::VectorXd& u = compensated ? d.self_motion.residual : d.sensor_voltage;
  if (d.last_voltage.size() == 0) {  // the first tick: the filter starts from its input
    d.filtered_voltage = Eigen::VectorXd::Zero(u.size());  // in make_data's buffer
    d.last_voltage = u;
  }
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    d.filtered_voltage[i] =
        control::high_pass(d.filtered_voltage[i], u[i], d.last_voltage[i], tick, p.filter_tau);
  }
  d.last_voltage = u;

  switch (d.phase) {
    case Phase::kCruise: {
      if (d.off_course && p.resume_distance &&
          d.outcome.distance_travelled - d.turn_end_distance >= *p.resume_distance) {
        // Clear of the obstacle: back on course, turning on the spot once stopped (a turn at
        // speed swings the hull into a sideslip, which its nose cannot see ahead of).
        d.set_points.speed = 0;
        d.pending_bearing = d.course_bearing;
        d.turn_waits = true;
        d.off_course = false;
        record_event(d, Phase::kTurn);
        d.outcome.events.back().desired_bearing = d.course_bearing;
        return false;
      }
      if (!d.armed) {
        d.armed = p.rearm == control::Rearm::kDelay ? d.t >= d.armed_from : settled(p, d);
      }
      if (!d.armed) {
        d.filtered_voltage.setZero();  // re-armed with a fresh filter: the manoeuvre is forgotten
        return false;
      }
      if (!control::wall_detected(d.filtered_voltage, p)) return false;
      math::Vec3 d_est;
      if (p.estimator == control::Estimator::kPattern) {
        const WallEstimate w = estimate_wall_direction(m, d.self_motion, d.self_motion.residual);
        d_est = d.self_motion.q_WB * w.direction_B;
      } else {
        std::vector<math::Vec3> r;
        for (const model::Sensor& s : m.vehicle.sensors) r.push_back(s.position_N);
        d_est = d.q_WB * control::population_vector(d.filtered_voltage, r);
      }
      // The compensated detector steers from its estimated velocity. (The autopilot's speed loop
      // and the end of the reverse still read the true surge speed, as they do for the paper's.)
      const math::Vec3 v_W = compensated ? d.self_motion.q_WB * d.self_motion.v_B : d.q_WB * d.v_B;
      if (p.steering == control::Steering::kAlong && v_W.dot(d_est) <= 0) {
        d.filtered_voltage.setZero();  // an obstacle the hull moves away from: no manoeuvre
        return false;
      }
      const math::Vec3 away = control::steer_away(p.steering, v_W, d_est);
      d.pending_bearing = std::atan2(away.y(), away.x());
      if (!d.off_course) {
        d.course_bearing = d.set_points.bearing;
        d.off_course = true;
      }
      record_event(d, Phase::kReverse);
      AvoidanceEvent& e = d.outcome.events.back();
      const math::Vec3 estimated = d_est.normalized();
      e.estimated_direction = math::to_array(estimated);
      e.desired_bearing = d.pending_bearing;
      // The nearest obstacle's tangent plane gives the true direction to the wall.
      double nearest = std::numeric_limits<double>::infinity();
      math::Vec3 truth = math::Vec3::Zero();
      for (const flow::TangentPlane& tp : d.nearby) {
        const double dist = tp.normal.dot(d.p_WN - tp.point);
        if (dist < nearest) {
          nearest = dist;
          truth = -tp.normal;
        }
      }
      e.true_direction = math::to_array(truth);
      e.obstacle_distance = nearest;
      if (truth.norm() > 0) e.angle_error = std::acos(std::clamp(estimated.dot(truth), -1.0, 1.0));
      d.outcome.path_to_detection = d.outcome.distance_travelled;
      return true;
    }
    case Phase::kReverse:
      if (!d.outcome.stop_point && d.v_B.x() <= 0) {
        d.outcome.stop_point = math::to_array(d.p_WB);
        d.outcome.path_detection_to_stop =
            d.outcome.distance_travelled - d.outcome.path_to_detection;
      }
      if (d.v_B.x() > -p.reverse_speed) return true;
      d.set_points.speed = 0;  // stop reversing, turn to the bearing steered to
      d.set_points.bearing = d.pending_bearing;
      record_event(d, Phase::kTurn);
      return false;
    case Phase::kTurn:
      if (d.turn_waits) {
        d.set_points.speed = 0;  // a set-point change does not end the stop
        if (std::abs(d.v_B.x()) >= p.settle_speed_tolerance) return false;
        d.set_points.bearing = d.pending_bearing;
        d.turn_waits = false;
      }
      if (std::abs(control::heading_error(d.set_points.bearing, d.imu.yaw)) < p.bearing_tolerance &&
          std::abs(d.imu.r) < p.rate_tolerance) {
        d.set_points.speed = p.cruise_speed;
        d.armed = false;
        d.armed_from = d.t + p.rearm_delay;
        d.turn_end_distance = d.outcome.distance_travelled;
        record_event(d, Phase::kCruise);
      }
      return false;
  }
  return false;
}

// A controller from outside the library, at the same rate; its commands are held between ticks.
void external_tick(const model::Model& m, Data& d) {
  if (d.tick == 0) return;
  if (d.commands.size() != d.thrust.size()) d.commands = Eigen::VectorXd::Zero(d.thrust.size());
  d.external_controller(d.t, d.imu, d.sensor_voltage, d.commands);
  control::commands_to_forces(m.mixer, d.commands, d.thrust);
}

// The autopilot at its own rate; the thrust is held between its ticks.
void autopilot_tick(const model::Model& m, Data& d) {
  // The depth and speed differences are divided by the real tick interval.
  const double tick = d.tick;
  if (tick == 0) return;
  const auto& changes = m.mission.changes;
  while (d.next_change < changes.size() && changes[d.next_change].t <= d.t + 0.5 * m.sim.dt) {
    const model::SetPointChange& c = changes[d.next_change++];
    if (c.speed) d.set_points.speed = *c.speed;
    if (c.depth) d.set_points.depth = *c.depth;
    if (c.bearing) {
      d.set_points.bearing = *c.bearing;
      d.course_bearing = *c.bearing;  // the course an avoidance manoeuvre returns to
      if (d.turn_waits) d.pending_bearing = *c.bearing;
    }
    if (c.pitch) d.set_points.pitch = *c.pitch;
  }
  const hydro::DragParams& drag = m.vehicle.drag;
  const double feedforward = 0.5 * m.water.density * drag.c_forward * drag.area_forward;
  const bool full_reverse = m.mission.avoidance.enabled && avoid_walls(m, d, tick);
  d.desired_wrench = control::autopilot(m.vehicle.params.autopilot, d.set_points, d.imu, d.v_B.x(),
                                        feedforward, tick, d.autopilot);
  // Full reverse: ask for more surge than there is; the mixer keeps depth and attitude and
  // gives surge what is left.
  if (full_reverse) d.desired_wrench[0] = -m.thrust_limits.sum();
  control::mix(m.mixer, d.desired_wrench, d.thrust);
}

}  // namespace

void control(const model::Model& m, Data& d) {
  if (d.external_controller) return external_tick(m, d);
  if (m.mission.enabled) return autopilot_tick(m, d);
  const control::SchedulePiece* piece = control::piece_at(m.schedule, d.t);
  if (piece == nullptr) {
    d.thrust.setZero();
  } else if (piece->kind == control::SchedulePiece::Kind::kThrusters) {
    d.thrust = piece->forces.cwiseMax(-m.thrust_limits).cwiseMin(m.thrust_limits);
  } else {
    control::mix(m.mixer, piece->wrench, d.thrust);  // as the autopilot: attitude and heave first
  }
}

}  // namespace snookie::sim
