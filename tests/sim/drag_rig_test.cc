// The drag-rig experiment of Figs. 6-8: a sphere with sensors dragged past a vertical cylinder.
#include "sim/drag_rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace snookie::sim {
namespace {

using math::Vec3;

constexpr double kPi = std::numbers::pi;

// Fig. 6: sphere diameter 15 cm at 10 cm/s, cylinder diameter 9 cm, closest sensor-to-cylinder
// distance 1.5 cm.
constexpr double kSphereRadius = 0.075, kSpeed = 0.1, kCylinderRadius = 0.045, kPaperGap = 0.015;

// Sensors on the equator: azimuth 0 faces the cylinder (+y, left of the +x motion), 180° the
// other way (right).
DragRig rig_with_two_sensors(double gap) {
  DragRig rig;
  rig.cylinder_offset = offset_for_sensor_gap(rig.sphere_radius, rig.cylinder_radius, gap);
  rig.sensors.push_back({"left", kPi / 2, 0, {}});
  rig.sensors.push_back({"right", kPi / 2, kPi, {}});
  return rig;
}

// eqs (6)-(7) written out for an equator sensor at lateral offset y_s (±a) while the centre is
// at x = V t: the cylinder (axis along z at (0, Y)) replaced by its tangent plane at the point
// nearest the centre.
double closed_form_speed(double t, double y_s, double Y) {
  const double a = kSphereRadius;
  auto dipole = [a](const Vec3& r, const Vec3& V) {
    const double rn = r.norm();
    return Vec3(std::pow(a, 3) / (2 * std::pow(rn, 5)) * (3 * V.dot(r) * r - rn * rn * V));
  };
  const Vec3 c(kSpeed * t, 0, 0), V(kSpeed, 0, 0);
  const Vec3 from_axis = c - Vec3(0, Y, 0);  // in the xy plane
  const double rho = from_axis.norm();
  const Vec3 D = (rho - kCylinderRadius) * from_axis / rho;  // wall to centre
  const Vec3 Vm = V - 2 * D * D.dot(V) / D.squaredNorm();
  const Vec3 r(0, y_s, 0);  // sensor relative to the centre
  const Vec3 s(-1, 0, 0);   // backwards along the meridian at the equator
  return (dipole(r, V) + dipole(2 * D + r, Vm) - V).dot(s);
}

TEST(DragRig, OffsetForSensorGapGeometry) {
  // The paper's rig: 7.5 + 1.5 + 4.5 cm between the path and the cylinder axis.
  EXPECT_NEAR(offset_for_sensor_gap(kSphereRadius, kCylinderRadius, kPaperGap), 0.135, 1e-15);
  EXPECT_NEAR(DragRig{}.cylinder_offset, 0.135, 1e-15);  // the default is Fig. 6's set-up
  for (double gap : {0.01, 0.02, 0.04, 0.08}) {
    const double Y = offset_for_sensor_gap(kSphereRadius, kCylinderRadius, gap);
    // Over the pass the cylinder-facing equator sensor is at (V t, a); its distance to the
    // cylinder surface is √((Vt)² + (Y - a)²) - R_c, smallest at t = 0: the gap.
    double closest = 1e9;
    for (double t = -5; t <= 5; t += 1e-3) {
      closest = std::min(closest, std::hypot(kSpeed * t, Y - kSphereRadius) - kCylinderRadius);
    }
    EXPECT_NEAR(closest, gap, 1e-12) << gap;  // t = 0 is on the 1 ms grid: rounding only
  }
}

TEST(DragRig, SpeedTraceIsEquationsSixAndSeven) {
  const DragRig rig = rig_with_two_sensors(kPaperGap);
  const flow::MirrorSphereFlow flow;
  const DragRigTrace trace = run_drag_rig(rig, flow);
  ASSERT_EQ(trace.time.size(), 10001u);
  for (size_t k = 0; k < trace.time.size(); k += 50) {
    const double t = trace.time[k];
    // Same closed form evaluated twice: rounding only.
    EXPECT_NEAR(trace.speed[0][k], closed_form_speed(t, kSphereRadius, rig.cylinder_offset), 1e-14)
        << t;
    EXPECT_NEAR(trace.speed[1][k], closed_form_speed(t, -kSphereRadius, rig.cylinder_offset), 1e-14)
        << t;
  }
  // At closest approach the tangent plane is parallel to the motion, D = (0, -d, 0) with
  // d = Y - R_c, V' = V, and both dipoles act across the motion at the sensor:
  //   v_s = (3/2) V + a³ V / (2 (2d ∓ a)³)   (- for the wall-side sensor, + for the far side).
  const size_t mid = trace.time.size() / 2;
  ASSERT_NEAR(trace.time[mid], 0, 1e-12);
  const double a = kSphereRadius, d = rig.cylinder_offset - kCylinderRadius;
  EXPECT_NEAR(trace.speed[0][mid],
              1.5 * kSpeed + std::pow(a, 3) * kSpeed / (2 * std::pow(2 * d - a, 3)), 1e-14);
  EXPECT_NEAR(trace.speed[1][mid],
              1.5 * kSpeed + std::pow(a, 3) * kSpeed / (2 * std::pow(2 * d + a, 3)), 1e-14);
}

TEST(DragRig, CylinderSideSensorChangesMore) {
  const DragRig rig = rig_with_two_sensors(kPaperGap);
  const flow::MirrorSphereFlow flow;
  const DragRigTrace trace = run_drag_rig(rig, flow);
  const TraceSummary left = summarize(trace.time, trace.voltage[0]);
  const TraceSummary right = summarize(trace.time, trace.voltage[1]);
  // Faster flow between sphere and cylinder cools the bead: the voltage rises.
  EXPECT_GT(left.peak_change, 0);
  EXPECT_GT(std::abs(left.peak_change), 2 * std::abs(right.peak_change));
  // The peak comes at closest approach, delayed by the thermistor's lag (τ ≈ 30 ms ≪ the pass
  // time a/V = 0.75 s): within 0.1 s of t = 0.
  EXPECT_NEAR(left.peak_time, 0, 0.1);
  std::printf("drag rig, gap 1.5 cm: peak change left %.4f mV at %.3f s, right %.4f mV\n",
              1e3 * left.peak_change, left.peak_time, 1e3 * right.peak_change);
}

// Quasi-steady check of the peak: the pass is slow against the thermistor (τ ≈ 30 ms, pass
// time ~1 s), so the peak voltage is the steady voltage at the peak flow speed, to second order
// in τ/T_pass.
TEST(DragRig, PeakChangeGrowsAsTheGapShrinks) {
  const flow::MirrorSphereFlow flow;
  double previous = 1e9;
  for (double gap : {0.01, 0.02, 0.04, 0.08}) {
    const DragRig rig = rig_with_two_sensors(gap);
    const DragRigTrace trace = run_drag_rig(rig, flow);
    const TraceSummary left = summarize(trace.time, trace.voltage[0]);
    EXPECT_GT(left.peak_change, 0) << gap;
    EXPECT_LT(left.peak_change, previous) << gap;  // gaps in increasing order: changes fall
    previous = left.peak_change;
    // Independent estimate: steady voltages (bisection here) at the closed-form speeds.
    const Thermistor p;
    auto steady_u = [&](double v) {
      auto bal = [&](double T) {
        return p.current * p.current * p.R0 * std::exp(p.beta * (1 / p.T0 - 1 / T)) -
               (p.A + p.B * std::pow(std::abs(v), p.n)) * (T - rig.water_temperature);
      };
      double lo = rig.water_temperature, hi = lo + 500;
      for (int i = 0; i < 200; ++i) (bal(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
      return p.current * p.R0 * std::exp(p.beta * (1 / p.T0 - 2 / (lo + hi)));
    };
    const double v_start = closed_form_speed(-rig.half_window, kSphereRadius, rig.cylinder_offset);
    double v_peak = 0;  // the largest speed of the pass, closed form on the rig's time grid
    for (double t : trace.time)
      v_peak = std::max(v_peak, closed_form_speed(t, kSphereRadius, rig.cylinder_offset));
    const double quasi_steady = steady_u(v_peak) - steady_u(v_start);
    // The lag shifts the peak by ~τ but lowers it only at second order, ~(τ/T_w)²/2 with T_w
    // the width of the peak, at least gap/V: ≤ (0.025/0.1)²/2 ≈ 3 % at 1 cm, less beyond.
    // Tolerance 3 % of the change. And by the comparison principle for dT/dt = f(T, v(t)) from
    // a steady start, T never falls below the lowest quasi-steady temperature: U ≤ U_ss(v_peak).
    EXPECT_NEAR(left.peak_change, quasi_steady, 0.03 * quasi_steady) << gap;
    EXPECT_LE(left.peak_change, quasi_steady + 1e-12) << gap;  // + rounding of the two bisections
    std::printf("gap %.0f cm: peak change %.4f mV (quasi-steady %.4f mV)\n", 100 * gap,
                1e3 * left.peak_change, 1e3 * quasi_steady);
  }
}

}  // namespace
}  // namespace snookie::sim
