// snookie/sensor.h: the thermistor's steady state against its heat balance, and the drag rig
// against the flow's closed form far from the cylinder.
#include "snookie/sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "snookie/error.h"

namespace snookie {
namespace {

// eqs (1)-(4) in the steady state: the electrical power I²R(T) equals the heat carried off,
// (A + B vⁿ)(T - T∞), with R(T) = R0 exp[β (1/T0 - 1/T)] and U = R·I.
TEST(SensorApi, SteadyStateBalancesTheHeat) {
  const Thermistor t;
  const double t_inf = 293.15;
  for (double v : {0.0, 0.01, 0.1, 1.0}) {
    const SteadyState s = thermistor_steady_state(t, v, t_inf);
    const double r = t.R0 * std::exp(t.beta * (1 / t.T0 - 1 / s.temperature));
    EXPECT_NEAR(s.resistance, r, 1e-9 * r) << v;
    EXPECT_NEAR(s.voltage, r * t.current, 1e-9) << v;
    const double heat = (t.A + t.B * std::pow(v, t.n)) * (s.temperature - t_inf);
    EXPECT_NEAR(t.current * t.current * r, heat, 1e-9 * heat) << v;
    EXPECT_GT(s.time_constant, 0) << v;
    if (v > 0) {
      // dU/dv against a central difference of the steady voltage.
      const double h =
          1e-3 * v;  // wide enough that the temperature solver's tolerance is negligible
      const double du = (thermistor_steady_state(t, v + h, t_inf).voltage -
                         thermistor_steady_state(t, v - h, t_inf).voltage) /
                        (2 * h);
      EXPECT_NEAR(s.sensitivity, du, 1e-4 * std::abs(du)) << v;
    } else {
      EXPECT_TRUE(std::isnan(s.sensitivity));
    }
  }
}

TEST(SensorApi, BadConstantsThrowNamingTheKey) {
  Thermistor t;
  t.A = -1;
  try {
    thermistor_steady_state(t, 0.1);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "A");
  }
  EXPECT_THROW(thermistor_steady_state(Thermistor{}, -0.1), Error);
  EXPECT_THROW(thermistor_steady_state(Thermistor{}, 0.1, 0), Error);
  DragRig rig;
  rig.cylinder_offset = 0.1;  // the cylinder would cut the sphere's path
  EXPECT_THROW(run_drag_rig(rig), Error);
  DragRig unknown;
  unknown.flow_model = "panel";
  try {
    run_drag_rig(unknown);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "flow_model");
  }
}

// Under the exact flow the rig starts at the same free-stream state (the cylinder is far) and
// its peak is larger: the sphere answers its image's flow, which the mirror model leaves out.
TEST(SensorApi, DragRigUnderTheExactFlow) {
  DragRig rig;
  rig.cylinder_offset =
      cylinder_offset_for_sensor_gap(rig.sphere_radius, rig.cylinder_radius, 0.015);
  rig.sensors = {RigSensor{"left", M_PI / 2, 0, Thermistor{}}};
  const DragRigTrace mirror = run_drag_rig(rig);
  rig.flow_model = "exact";
  const DragRigTrace exact = run_drag_rig(rig);
  EXPECT_NEAR(exact.speed[0].front(), mirror.speed[0].front(), 1e-4);
  const TraceSummary m = summarize(mirror.time, mirror.voltage[0]);
  const TraceSummary e = summarize(exact.time, exact.voltage[0]);
  EXPECT_GT(e.peak_change, 1.5 * m.peak_change);
}

// Far from the cylinder the sphere moves through still water: the slip at the equator is
// 1.5·V (the dipole's closed form), so the sensor sits at the steady state for 0.15 m/s.
TEST(SensorApi, DragRigStartsAtTheFreeStreamSteadyState) {
  DragRig rig;
  rig.cylinder_offset =
      cylinder_offset_for_sensor_gap(rig.sphere_radius, rig.cylinder_radius, 0.015);
  EXPECT_NEAR(rig.cylinder_offset, 0.075 + 0.015 + 0.045, 1e-15);
  rig.half_window = 20;  // the cylinder's image is weak at 2 m
  rig.sensors = {RigSensor{"left", M_PI / 2, 0, Thermistor{}},
                 RigSensor{"right", M_PI / 2, M_PI, Thermistor{}}};
  const DragRigTrace tr = run_drag_rig(rig);
  ASSERT_EQ(tr.voltage.size(), 2u);
  ASSERT_EQ(tr.time.size(), tr.voltage[0].size());
  EXPECT_NEAR(tr.time.front(), -20, 1e-12);
  EXPECT_NEAR(std::abs(tr.speed[0].front()), 1.5 * rig.speed, 2e-4);
  const SteadyState free = thermistor_steady_state(Thermistor{}, 1.5 * rig.speed);
  EXPECT_NEAR(tr.voltage[0].front(), free.voltage, 2e-4);
  // The sensor facing the cylinder changes most; the summary finds its peak near t = 0.
  const TraceSummary left = summarize(tr.time, tr.voltage[0]);
  const TraceSummary right = summarize(tr.time, tr.voltage[1]);
  EXPECT_GT(std::abs(left.peak_change), 5 * std::abs(right.peak_change));
  EXPECT_LT(std::abs(left.peak_time), 0.2);
  EXPECT_EQ(left.baseline, tr.voltage[0].front());
}

}  // namespace
}  // namespace snookie
