#include "control/imu.h"

#include "control/pd.h"

namespace snookie::control {

ImuReading read_imu(const math::Vec3& p_WB, const math::Quat& q_WB, const math::Vec3& w_B,
                    const ImuNoise& noise, Rng& rng) {
  // The true values: depth = -z (world z up), rpy of R_WB, body rates as they are.
  const math::Vec3 rpy = math::rpy_from_quat(q_WB.normalized());
  ImuReading m{-p_WB.z(), rpy.x(), rpy.y(), rpy.z(), w_B.x(), w_B.y(), w_B.z()};

  // Bias plus scaled standard normal; σ = 0 leaves the engine untouched.
  std::normal_distribution<double> unit(0.0, 1.0);
  auto corrupt = [&](double& value, const ImuChannelNoise& n) {
    value += n.bias;
    if (n.stddev != 0) value += n.stddev * unit(rng);
  };
  corrupt(m.depth, noise.depth);
  corrupt(m.roll, noise.roll);
  corrupt(m.pitch, noise.pitch);
  corrupt(m.yaw, noise.yaw);
  corrupt(m.p, noise.p);
  corrupt(m.q, noise.q);
  corrupt(m.r, noise.r);

  // atan2 may return -π; the unit reports (-π, π].
  m.roll = wrap_angle(m.roll);
  m.yaw = wrap_angle(m.yaw);
  return m;
}

}  // namespace snookie::control
