#include "sim/wall_direction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "sensors/thermistor.h"

namespace snookie::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A direction at polar angle α from body x and azimuth β from body +y towards +z.
math::Vec3 direction(double alpha, double beta) {
  return {std::cos(alpha), std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta)};
}

// |v_s| of every sensor for the nose (at the body origin, moving with `velocity`) beside
// `planes`, body axes.
void flow_speeds(const model::Model& m, const math::Vec3& velocity,
                 const std::vector<flow::TangentPlane>& planes, Eigen::VectorXd& out) {
  body_sensor_speeds(m, velocity, planes, out);
  out = out.cwiseAbs();
}

// The Nelder-Mead simplex method (reflection 1, expansion 2, contraction and shrink 1/2) from
// x0 with initial edges `scale`, until the simplex's values agree to 1e-12 of the best, its size
// falls below 1e-9, or 3 000 evaluations; returns the best value and point.
template <typename F>
std::pair<double, Eigen::Vector3d> nelder_mead(F&& f, const Eigen::Vector3d& x0,
                                               const Eigen::Vector3d& scale) {
  std::array<Eigen::Vector3d, 4> x;
  std::array<double, 4> v{};
  x[0] = x0;
  for (int i = 0; i < 3; ++i) {
    x[static_cast<size_t>(i + 1)] = x0;
    x[static_cast<size_t>(i + 1)][i] += scale[i];
  }
  for (size_t i = 0; i < 4; ++i) v[i] = f(x[i]);
  for (int evaluations = 4; evaluations < 3000;) {
    std::array<size_t, 4> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    const size_t best = order[0], worst = order[3], second = order[2];
    // Converged when the values agree or the simplex has shrunk to nothing (an exact fit's
    // values never agree relatively, its best being 0).
    double size = 0;
    for (size_t i = 0; i < 4; ++i) size = std::max(size, (x[i] - x[best]).cwiseAbs().maxCoeff());
    if (v[worst] - v[best] <= 1e-12 * v[best] || size < 1e-9) break;
    const Eigen::Vector3d centre = (x[order[0]] + x[order[1]] + x[order[2]]) / 3;
    const Eigen::Vector3d reflected = centre + (centre - x[worst]);
    const double fr = f(reflected);
    ++evaluations;
    if (fr < v[best]) {
      const Eigen::Vector3d expanded = centre + 2 * (centre - x[worst]);
      const double fe = f(expanded);
      ++evaluations;
      if (fe < fr) {
        x[worst] = expanded, v[worst] = fe;
      } else {
        x[worst] = reflected, v[worst] = fr;
      }
    } else if (fr < v[second]) {
      x[worst] = reflected, v[worst] = fr;
    } else {
      const Eigen::Vector3d contracted = centre + 0.5 * (x[worst] - centre);
      const double fc = f(contracted);
      ++evaluations;
      if (fc < v[worst]) {
        x[worst] = contracted, v[worst] = fc;
      } else {
        for (const size_t i : {order[1], order[2], order[3]}) {
          x[i] = x[best] + 0.5 * (x[i] - x[best]);
          v[i] = f(x[i]);
          ++evaluations;
        }
      }
    }
  }
  const size_t best = static_cast<size_t>(std::min_element(v.begin(), v.end()) - v.begin());
  return {v[best], x[best]};
}

}  // namespace

WallEstimate estimate_wall_direction(const model::Model& m, const SelfMotion& s,
                                     const Eigen::VectorXd& residual) {
  const model::Vehicle& v = m.vehicle;
  const math::Vec3 velocity = s.v_B + s.w_B.cross(v.r_GN);
  Eigen::VectorXd free_speed;
  flow_speeds(m, velocity, {}, free_speed);
  // The measured change of |v_s|: the residual over the steady sensitivity (a small-signal
  // inversion; the thermistors' lag of 20-30 ms is left in).
  const auto n = free_speed.size();
  Eigen::VectorXd measured(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sensitivity =
        sensors::steady_sensitivity(v.sensors[static_cast<size_t>(i)].thermistor,
                                    std::max(free_speed[i], 1e-4), m.water.temperature);
    measured[i] = residual[i] / sensitivity;
  }
  const double measured_norm = measured.norm();
  WallEstimate best;
  if (!(measured_norm > 0)) return best;
  // Least squares on the changes themselves, not only their shape: the magnitude tells a near
  // plane at a small angle from a far one at a larger angle, which the shape alone confuses.
  Eigen::VectorXd speed;
  // x = (α, β, ln gap); the gap is held within [1 mm, 5 m], where the flow model is finite.
  auto gap_of = [](double ln_gap) {
    return std::exp(std::clamp(ln_gap, std::log(1e-3), std::log(5.0)));
  };
  auto error = [&](const Eigen::Vector3d& x) {
    const math::Vec3 d = direction(x[0], x[1]);
    const std::vector<flow::TangentPlane> plane{{0, (v.params.radius + gap_of(x[2])) * d, -d}};
    flow_speeds(m, velocity, plane, speed);
    return (speed - free_speed - measured).squaredNorm();
  };
  // Coarse: 10° in polar angle up to 100°, 20° in azimuth, gaps from 2 cm to 64 cm by 2x; then
  // Nelder-Mead from the best starts (the error has narrow valleys along which angle and
  // distance trade, so a grid alone, or steps along the axes, land beside the minimum).
  constexpr double kDeg = kPi / 180;
  // The best gap of each grid direction, and a search from the 24 best of those: the error has
  // several valleys (planes mirrored about the nose axis, angle traded for distance), and the
  // grid's best alone may sit in the wrong one.
  std::vector<std::pair<double, Eigen::Vector3d>> starts;
  for (int a = 0; a <= 10; ++a) {
    for (int b = 0; b < (a == 0 ? 1 : 18); ++b) {
      std::pair<double, Eigen::Vector3d> slot{std::numeric_limits<double>::infinity(),
                                              Eigen::Vector3d::Zero()};
      for (int k = 0; k <= 5; ++k) {
        const Eigen::Vector3d x(10 * a * kDeg, 20 * b * kDeg, std::log(0.02) + k * std::log(2.0));
        const double e = error(x);
        if (e < slot.first) slot = {e, x};
      }
      starts.push_back(slot);
    }
  }
  constexpr size_t kStarts = 24;
  std::partial_sort(starts.begin(), starts.begin() + kStarts, starts.end(),
                    [](const auto& p, const auto& q) { return p.first < q.first; });
  starts.resize(kStarts);
  double best_error = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_x = starts.front().second;
  for (const auto& start : starts) {
    const auto [e, x] =
        nelder_mead(error, start.second, Eigen::Vector3d(5 * kDeg, 10 * kDeg, 0.35));
    if (e < best_error) best_error = e, best_x = x;
  }
  const math::Vec3 d = direction(best_x[0], best_x[1]);
  const std::vector<flow::TangentPlane> plane{{0, (v.params.radius + gap_of(best_x[2])) * d, -d}};
  flow_speeds(m, velocity, plane, speed);
  const Eigen::VectorXd change = speed - free_speed;
  const double norm = change.norm();
  best = {d, gap_of(best_x[2]), norm > 0 ? change.dot(measured) / (norm * measured_norm) : 0};
  return best;
}

}  // namespace snookie::sim
