#include "hydro/capsule.h"

#include <numbers>

namespace snookie::hydro {

double capsule_volume(double a, double length) {
  const double pi = std::numbers::pi;
  return pi * (4.0 * a * a * a / 3.0 + a * a * (length - 2 * a));
}

math::Mat3 capsule_inertia(double a, double length, double mass) {
  const double pi = std::numbers::pi;
  const double h = length - 2 * a;
  const double volume = capsule_volume(a, length);
  const double m_c = mass * pi * a * a * h / volume;
  const double m_s = mass * 4.0 / 3.0 * pi * a * a * a / volume;
  const double a2 = a * a;
  const double ixx = m_c * a2 / 2 + m_s * 2 * a2 / 5;
  const double iyy = m_c * (h * h / 12 + a2 / 4) + m_s * (2 * a2 / 5 + h * h / 4 + 3 * a * h / 8);
  return math::Vec3(ixx, iyy, iyy).asDiagonal();
}

}  // namespace snookie::hydro
