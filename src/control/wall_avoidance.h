// Wall detection and avoidance (paper §VI): high-pass filtered sensor voltages, a double
// detection criterion, the population vector, and the stop-reverse-turn manoeuvre.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/autopilot.h"
#include "math/rotation.h"

namespace snookie::control {

// Which of §VI's two criteria a detection needs. kBoth is the paper's. With a sensor ring
// symmetric about the nose axis, an obstacle straight ahead changes every voltage alike and the
// pairwise difference never rises (docs/control.md); kNorm, the norm alone, sees it.
enum class DetectionCriterion { kBoth, kNorm };
const char* criterion_name(DetectionCriterion c);  // "both", "norm"

// What the criterion looks at. kPaper: the filtered voltages themselves (§VI). kCompensated: the
// filtered residual U - U_pred, U_pred the voltages the vehicle's own motion would give in free
// water (sim/self_motion.h), so that its turns and sideslip raise no detection.
enum class Detector { kPaper, kCompensated };
const char* detector_name(Detector d);  // "paper", "compensated"

// How a detection's direction to the obstacle is estimated. kPopulation: §VI's population
// vector of the filtered input. kPattern (needs the compensated detector): the direction whose
// tangent plane, in the vehicle's own flow model, best explains the residual's pattern
// (sim/wall_direction.h).
enum class Estimator { kPopulation, kPattern };
const char* estimator_name(Estimator e);  // "population", "pattern"

// Where the manoeuvre turns. kMirror: §VI's mirrored velocity, V reflected at the obstacle's
// tangent plane. kAlong: V's part within that plane, so that the hull swims along the wall
// (the shortest turn away from it); straight at a wall, where nothing of V lies in the plane,
// to the left of it.
enum class Steering { kMirror, kAlong };
const char* steering_name(Steering s);  // "mirror", "along"

// What arms detection again after a manoeuvre. kDelay: a clock, `rearm_delay` after the turn.
// kSettled: the first tick at which the cruise has settled: the body velocity within
// `settle_speed_tolerance` of (speed set point, 0, 0) (the sway left out for the compensated
// detector, which predicts the sideslip's flow), the bearing within `bearing_tolerance` of its
// set point and |r| below `rate_tolerance`. Both rules start the filter afresh.
enum class Rearm { kDelay, kSettled };
const char* rearm_name(Rearm r);  // "delay", "settled"

struct AvoidanceParams {
  bool enabled = false;
  double filter_tau = 2.0;  // high-pass time constant [s]
  DetectionCriterion criterion = DetectionCriterion::kBoth;
  Detector detector = Detector::kPaper;
  Estimator estimator = Estimator::kPopulation;
  double difference_threshold = 1e-3;  // largest pairwise filtered difference must exceed [V]
  double norm_threshold = 1e-3;        // Euclidean norm of the filtered voltages must exceed [V]
  // Backward speed at which the reverse ends and the turn begins [m/s]. The paper says 0.5 m/s;
  // a tenth of it may be meant (see docs/control.md).
  double reverse_speed = 0.5;
  double bearing_tolerance = 5.0 * M_PI / 180;  // the turn ends within this of the bearing [rad]
  double rate_tolerance = 0.05;                 // ... and with |r| below this [rad/s]
  double cruise_speed = 0.1;                    // speed after the manoeuvre [m/s]
  // Detection is re-armed this long after the turn ends [s]: the speed-up back to cruise moves
  // every voltage by hundreds of millivolts, which the filter must first forget.
  double rearm_delay = 6.0;
  Steering steering = Steering::kMirror;
  Rearm rearm = Rearm::kDelay;
  double settle_speed_tolerance = 0.005;  // kSettled, and a stop before turning back [m/s]
  // After this much cruise [m] since the last turn without another detection, the bearing
  // returns to the course: the one held before the first detection, or the mission's latest
  // bearing change since. None: the new bearing is kept (§VI).
  std::optional<double> resume_distance;
};

// Exponential high-pass filter, impulse-invariant form: after a unit step of the input at a
// sample, the output at the samples that follow is exactly exp(-t/τ).
//   y_k = exp(-h/τ) y_{k-1} + (u_k - u_{k-1})
double high_pass(double y_prev, double u, double u_prev, double h, double tau);

// §VI's double criterion on the filtered voltages Ū [V] (or the norm alone, as p.criterion says).
bool wall_detected(const Eigen::VectorXd& filtered, const AvoidanceParams& p);

// The population vector D_est = Σ Ū_i r_i, r_i = sensor position relative to the nose centre.
math::Vec3 population_vector(const Eigen::VectorXd& filtered, const std::vector<math::Vec3>& r);

// V mirrored at the plane perpendicular to d: V - 2 (V·d̂) d̂.
math::Vec3 mirror_velocity(const math::Vec3& V, const math::Vec3& d);

// V's part in the plane perpendicular to d: V - (V·d̂) d̂. Where that part is less than a
// thousandth of |V| (V along d), the unit vector ẑ × d̂ instead (to the left of d seen from
// above; d vertical, V itself).
math::Vec3 along_velocity(const math::Vec3& V, const math::Vec3& d);

// The velocity the manoeuvre turns to: mirror_velocity or along_velocity, as `s` says.
math::Vec3 steer_away(Steering s, const math::Vec3& V, const math::Vec3& d);

}  // namespace snookie::control
