#include "sim/data.h"

#include "physics/bullet_world.h"
#include "sim/stages.h"

namespace snookie::sim {

Data::Data() = default;
Data::~Data() = default;
Data::Data(Data&&) noexcept = default;
Data& Data::operator=(Data&&) noexcept = default;

Data make_data(const model::Model& model) {
  Data d;
  d.p_WB = model.start.p_WB;
  d.q_WB = model.start.q_WB.normalized();
  d.v_B = model.start.v_B;
  d.w_B = model.start.w_B;
  d.set_points = model.mission.initial;
  d.rng.seed(model.mission.imu_seed);
  d.thrust =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.vehicle.params.thrusters.size()));
  if (model.mission.enabled && model.mission.avoidance.enabled) {
    d.filtered_voltage =
        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.vehicle.sensors.size()));
  }
  d.world = std::make_unique<physics::BulletWorld>(model);  // takes d's state in each step
  settle_sensors(model, d);
  return d;
}

}  // namespace snookie::sim
