// Motor mixing (paper §V-D): from the body wrench the PD loops ask for to the six thruster
// forces, with priorities when the thrusters saturate, and the motor command format.
#pragma once

#include "math/rotation.h"

namespace snookie::control {

// Built once from the vehicle's thruster matrix and limits, then shared read-only.
struct Mixer {
  Eigen::MatrixXd pinv;       // N x 6 minimum-norm pseudo-inverse of the thruster matrix
  Eigen::VectorXd max_force;  // per-thruster |force| limit [N], > 0, in thruster order
};

// thruster_matrix: 6 x N, column i the wrench (force; moment about G) of thruster i per newton
// (model::Vehicle::thruster_matrix); max_force: N limits [N]. Throws std::invalid_argument when
// the sizes disagree or a limit is not positive and finite.
Mixer make_mixer(const Eigen::Matrix<double, 6, Eigen::Dynamic>& thruster_matrix,
                 const Eigen::VectorXd& max_force);

// Thruster forces [N] for the body wrench (surge X, sway Y, heave Z [N]; roll K, pitch M,
// yaw N [N m]) with |forces[i]| <= max_force[i] always. Priorities:
//   1. f_att = pinv · (0, Y, Z, K, M, N): depth and attitude (sway, which Snookie cannot
//      produce, drops out in the least-squares sense as in control::allocate);
//   2. if f_att alone exceeds a limit, it is scaled uniformly by the largest k < 1 that fits, so
//      the attitude wrench keeps its direction;
//   3. f = k·f_att + s·f_surge with f_surge = pinv · (X, 0, 0, 0, 0, 0) and s the largest value
//      in [0, 1] that keeps every thruster within its limit.
// So a feasible wrench is reproduced exactly; an infeasible surge request keeps heave, roll,
// pitch and yaw exactly and puts at least one thruster at its limit. `forces` is resized to N
// when needed; at that size the call does not allocate.
void mix(const Mixer& mixer, const math::Vec6& wrench, Eigen::VectorXd& forces);
inline Eigen::VectorXd mix(const Mixer& mixer, const math::Vec6& wrench) {
  Eigen::VectorXd forces;
  mix(mixer, wrench, forces);
  return forces;
}

// Motor command format of the hardware: a signed command in [-1, 1] per motor, the fraction of
// full thrust (+1 full forward, -1 full reverse), linear in force until a motor model exists
// (§V-D). Commands outside [-1, 1] are clipped.
double force_to_command(double force, double max_force);    // [N], [N] -> [-1, 1]
double command_to_force(double command, double max_force);  // [-1, 1], [N] -> [N]

// The same for all thrusters, with the mixer's limits; outputs resized to N when needed.
void forces_to_commands(const Mixer& mixer, const Eigen::VectorXd& forces,
                        Eigen::VectorXd& commands);
void commands_to_forces(const Mixer& mixer, const Eigen::VectorXd& commands,
                        Eigen::VectorXd& forces);

}  // namespace snookie::control
