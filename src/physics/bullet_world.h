// The wall around Bullet: the hull as a capsule rigid body among static obstacles. Only this
// folder includes Bullet headers; the rest of snookie speaks Eigen.
#pragma once

#include <memory>
#include <vector>

#include "math/rotation.h"
#include "model/model.h"

namespace snookie::physics {

struct BodyState {
  math::Vec3 p_WB = math::Vec3::Zero();  // centre of gravity [m]
  math::Quat q_WB = math::Quat::Identity();
  math::Vec3 v_W = math::Vec3::Zero();  // linear velocity of G, world axes [m/s]
  math::Vec3 w_W = math::Vec3::Zero();  // angular velocity, world axes [rad/s]
};

struct ContactPoint {
  int obstacle = -1;                         // index into Model::obstacles
  math::Vec3 point_W = math::Vec3::Zero();   // contact point on the obstacle [m]
  math::Vec3 normal_W = math::Vec3::Zero();  // from the obstacle towards the hull [-]
  double distance = 0;                       // negative when penetrating [m]
};

class BulletWorld {
 public:
  explicit BulletWorld(const model::Model& model);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  void set_state(const BodyState& state);
  BodyState state() const;

  // Advances one tick of dt [s]. A pre-tick callback clears Bullet's accumulated forces and
  // applies F_W = m a_W and τ_W = I_W α_W, so that Bullet's integrator (gyroscopic term off)
  // gives the hull exactly the accelerations a_W [m/s²] and alpha_W [rad/s²]; contacts are then
  // resolved by Bullet's solver.
  void step(double dt, const math::Vec3& a_W, const math::Vec3& alpha_W);

  // Hull-obstacle contact points (distance <= 1 µm) found in the last step, at the positions
  // the step started from.
  const std::vector<ContactPoint>& contacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snookie::physics
