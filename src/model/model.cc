#include "model/model.h"

namespace snookie::model {

void finalize(Model& model, const VehicleParams& params) {
  model.vehicle = build_vehicle(params, model.water.density);
  model.thrust_limits.resize(static_cast<Eigen::Index>(params.thrusters.size()));
  for (size_t i = 0; i < params.thrusters.size(); ++i) {
    model.thrust_limits[static_cast<Eigen::Index>(i)] = params.thrusters[i].max_force;
  }
  model.mixer = control::make_mixer(model.vehicle.thruster_matrix, model.thrust_limits);
  model.obstacle_bounds.clear();
  for (const geometry::Obstacle& o : model.obstacles) {
    model.obstacle_bounds.push_back(geometry::bounding_sphere(o.shape));
  }
}

}  // namespace snookie::model
