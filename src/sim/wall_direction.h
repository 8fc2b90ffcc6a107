// The direction to an obstacle from the pattern of the lateral line's residual at a detection
// (docs/control.md, "Direction estimates"): the direction whose tangent plane, put into the
// vehicle's own flow model, changes the sensors' flow speeds most like the residual says.
#pragma once

#include <Eigen/Dense>

#include "math/rotation.h"
#include "model/model.h"
#include "sim/self_motion.h"

namespace snookie::sim {

struct WallEstimate {
  math::Vec3 direction_B = math::Vec3::UnitX();  // unit, from the nose towards the obstacle
  double gap = 0;    // the plane's distance from the nose surface that fitted best [m]
  double score = 0;  // cosine similarity of the fitted and measured patterns [-1, 1]
};

// From the residual U - U_pred [V] and the self-motion estimate it was formed with: the measured
// change of each sensor's flow speed is the residual over its steady sensitivity dU/d|v| at the
// predicted free-water speed; candidate planes (directions over the forward hemisphere and a
// little beyond, gaps of 5 to 40 cm) give predicted changes through Model::sensors.flow, and the
// best cosine similarity wins, refined to a degree.
WallEstimate estimate_wall_direction(const model::Model& m, const SelfMotion& s,
                                     const Eigen::VectorXd& residual);

}  // namespace snookie::sim
