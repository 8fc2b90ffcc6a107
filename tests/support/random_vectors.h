// Random directions and velocities for the flow tests.
#pragma once

#include <random>

#include "math/rotation.h"

namespace snookie::test {

// A direction drawn uniformly over the unit sphere.
inline math::Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  return math::Vec3(g(rng), g(rng), g(rng)).normalized();
}

// A velocity of uniform speed in [0.01, max_speed] [m/s] in a random direction.
inline math::Vec3 random_velocity(std::mt19937& rng, double max_speed) {
  std::uniform_real_distribution<double> speed(0.01, max_speed);
  return speed(rng) * random_unit(rng);
}

}  // namespace snookie::test
