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
  double score = 0;  // cosine of the fitted and measured patterns [-1, 1]
};

// From the residual U - U_pred [V] and the self-motion estimate it was formed with: the measured
// change of each sensor's flow speed is the residual over its steady sensitivity dU/d|v| at the
// predicted free-water speed; a plane at polar angle α, azimuth β and gap g gives predicted
// changes through Model::sensors.flow, and the plane whose changes are nearest in least squares
// wins (a grid of directions up to 100° from the axis and gaps of 2 to 64 cm, then Nelder-Mead
// from the 24 best grid directions). `score` is the cosine of the fitted and measured patterns.
WallEstimate estimate_wall_direction(const model::Model& m, const SelfMotion& s,
                                     const Eigen::VectorXd& residual);

}  // namespace snookie::sim
