#include "model/model.h"

#include <cmath>
#include <numbers>

namespace snookie::model {

void finalize(Model& model, const VehicleParams& params) {
  model.vehicle = build_vehicle(params, model.water.density);
  if (params.skin_friction) {
    // Blasius: a laminar boundary layer over the hull's length L on its wetted area S (the
    // capsule's), C_f = 1.328/√Re_L with Re_L = |V| L/ν, so ½ρ S C_f V² = 0.664 ρ S √(ν/L)
    // |V|^(3/2).
    const double a = params.radius, length = params.length;
    const double wetted =
        2 * std::numbers::pi * a * (length - 2 * a) + 4 * std::numbers::pi * a * a;
    model.vehicle.drag.skin_friction =
        0.664 * model.water.density * wetted * std::sqrt(model.water.kinematic_viscosity / length);
  }
  model.thrust_limits.resize(static_cast<Eigen::Index>(params.thrusters.size()));
  for (size_t i = 0; i < params.thrusters.size(); ++i) {
    model.thrust_limits[static_cast<Eigen::Index>(i)] = params.thrusters[i].max_force;
  }
  model.mixer = control::make_mixer(model.vehicle.thruster_matrix, model.thrust_limits);
  model.obstacle_bounds.clear();
  for (const geometry::Obstacle& o : model.obstacles) {
    model.obstacle_bounds.push_back(geometry::bounding_sphere(o.shape));
  }
  // A scan of a few dozen bounds is as cheap as a walk down a tree (BM_StepForest).
  constexpr size_t kIndexFrom = 32;
  model.obstacle_index =
      model.obstacles.size() >= kIndexFrom
          ? std::make_shared<const geometry::ObstacleIndex>(model.obstacle_bounds)
          : nullptr;
}

namespace {

bool indexed(const Model& m) {
  return m.obstacle_index && m.obstacle_index->size() == m.obstacles.size() &&
         m.obstacle_bounds.size() == m.obstacles.size();
}

void all(const Model& m, std::vector<int>& out) {
  for (size_t i = 0; i < m.obstacles.size(); ++i) out.push_back(static_cast<int>(i));
}

}  // namespace

void obstacles_near(const Model& m, const math::Vec3& p, double reach, std::vector<int>& out) {
  out.clear();
  if (indexed(m)) {
    m.obstacle_index->near_point(p, reach, out);
  } else {
    all(m, out);
  }
}

void obstacles_near(const Model& m, const math::Vec3& a, const math::Vec3& b, double reach,
                    std::vector<int>& out) {
  out.clear();
  if (indexed(m)) {
    m.obstacle_index->near_segment(a, b, reach, out);
  } else {
    all(m, out);
  }
}

hydro::HullPlant hull_plant(const Model& m) {
  const Vehicle& v = m.vehicle;
  return {v.mu,
          v.mu_inv,
          v.drag,
          v.r_GB,
          m.water.density,
          v.mass * m.water.gravity,
          m.water.density * m.water.gravity * v.volume};
}

}  // namespace snookie::model
