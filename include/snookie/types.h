// Plain value types of the public API. SI units; frames as in the simulator: world W right-handed
// with z up (depth = -z), body B at the centre of gravity with x forward, y left, z up.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace snookie {

// A vector (x, y, z).
using Vec3 = std::array<double, 3>;

// A unit quaternion (w, x, y, z): the rotation from body to world axes.
using Quat = std::array<double, 4>;
// Row-major matrices: m[row][column].
using Mat3 = std::array<std::array<double, 3>, 3>;
using Mat6 = std::array<std::array<double, 6>, 6>;
// A wrench (Fx, Fy, Fz, Mx, My, Mz) [N, N m].
using Wrench = std::array<double, 6>;

// How the thermistors are integrated over a physics step (world files: sensors.integrator).
enum class SensorIntegrator {
  kFast,   // closed-form thermistor step (default)
  kPaper,  // the paper's explicit Euler at 0.01 ms (§III)
};
const char* integrator_name(SensorIntegrator i);  // "fast", "paper"
// The integrator a name spells; none for another name.
std::optional<SensorIntegrator> integrator_from_name(std::string_view name);

}  // namespace snookie
