#include "control/wall_avoidance.h"

#include <cmath>

namespace snookie::control {

const char* criterion_name(DetectionCriterion c) {
  return c == DetectionCriterion::kNorm ? "norm" : "both";
}

const char* detector_name(Detector d) {
  return d == Detector::kCompensated ? "compensated" : "paper";
}

const char* estimator_name(Estimator e) {
  return e == Estimator::kPattern ? "pattern" : "population";
}

const char* steering_name(Steering s) { return s == Steering::kAlong ? "along" : "mirror"; }

const char* rearm_name(Rearm r) { return r == Rearm::kSettled ? "settled" : "delay"; }

double high_pass(double y_prev, double u, double u_prev, double h, double tau) {
  return std::exp(-h / tau) * y_prev + (u - u_prev);
}

bool wall_detected(const Eigen::VectorXd& filtered, const AvoidanceParams& p) {
  if (filtered.size() == 0) return false;
  const bool norm = filtered.norm() > p.norm_threshold;
  if (p.criterion == DetectionCriterion::kNorm) return norm;
  const double spread = filtered.maxCoeff() - filtered.minCoeff();  // largest pairwise difference
  return spread > p.difference_threshold && norm;
}

math::Vec3 population_vector(const Eigen::VectorXd& filtered, const std::vector<math::Vec3>& r) {
  math::Vec3 d = math::Vec3::Zero();
  for (size_t i = 0; i < r.size(); ++i) d += filtered[static_cast<Eigen::Index>(i)] * r[i];
  return d;
}

math::Vec3 mirror_velocity(const math::Vec3& V, const math::Vec3& d) {
  const double n = d.norm();
  if (!(n > 0)) return V;
  const math::Vec3 u = d / n;
  return V - 2 * V.dot(u) * u;
}

math::Vec3 along_velocity(const math::Vec3& V, const math::Vec3& d) {
  const double n = d.norm();
  if (!(n > 0)) return V;
  const math::Vec3 u = d / n;
  const math::Vec3 along = V - V.dot(u) * u;
  if (along.norm() >= 1e-3 * V.norm()) return along;
  const math::Vec3 left = math::Vec3::UnitZ().cross(u);
  return left.norm() > 1e-9 ? math::Vec3(left.normalized()) : V;
}

math::Vec3 steer_away(Steering s, const math::Vec3& V, const math::Vec3& d) {
  return s == Steering::kAlong ? along_velocity(V, d) : mirror_velocity(V, d);
}

}  // namespace snookie::control
