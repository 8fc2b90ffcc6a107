// Self-motion compensation (docs/control.md): the vehicle's own estimate of its motion, and the
// lateral-line voltages that motion alone would give in free water, so that a detector can look
// at what is left. The estimate uses only what the vehicle can know: the commanded thrust, its
// own dynamics model, the IMU at the controller's ticks and its launch velocity; no true state.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "math/rotation.h"
#include "model/model.h"

namespace snookie::sim {

struct Data;

struct SelfMotion {
  bool started = false;
  double t = 0;  // time of the last estimate [s]
  // The estimated state of G at that time: position, orientation (the IMU's), body velocity
  // (the observer's) and rates (the IMU's).
  math::Vec3 p_WB = math::Vec3::Zero();
  math::Quat q_WB = math::Quat::Identity();
  math::Vec3 v_B = math::Vec3::Zero(), w_B = math::Vec3::Zero();
  // The lateral line predicted for that motion in free water (the nose's dipole alone).
  Eigen::VectorXd speed, speed_before;      // v_s [m/s]
  Eigen::VectorXd temperature, resistance;  // [K], [Ω]
  Eigen::VectorXd voltage;                  // U_pred [V]
  Eigen::VectorXd residual;                 // U - U_pred [V]
};

// v_s (eq 7) of every sensor for the nose moving with nose_velocity_B [m/s] beside `planes`,
// all in body axes with the nose's centre at the origin: the vehicle's own flow model.
void body_sensor_speeds(const model::Model& m, const math::Vec3& nose_velocity_B,
                        const std::vector<flow::TangentPlane>& planes, Eigen::VectorXd& speed);

// At a controller tick (after the IMU is read, before this tick's thrust is chosen): the observer
// carries the last estimate to now through the vehicle's dynamics (hydro::rk4_step with the
// thrust commanded at the last tick, Data::tau_thrust of the step before), then takes the
// IMU's attitude and rates and corrects the vertical velocity by the depth's change; the
// predicted thermistors are carried over the same interval, and the residual is formed.
void estimate_self_motion(const model::Model& m, Data& d);

}  // namespace snookie::sim
