// The draws of a batch: a pure function of (spec seed, grid point, run index, value), within
// their distributions, and the grid swept point by point.
#include "batch/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "world/field_spec.h"

namespace snookie::batch {
namespace {

world::FieldSpec spec_of(const std::string& vary, long runs = 1) {
  return world::parse_field_spec("base: fig9_wall45.yaml\nseed: 3\nruns_per_point: " +
                                     std::to_string(runs) + "\nvary:\n" + vary,
                                 "spec.yaml", SNOOKIE_WORLDS_DIR);
}

TEST(Sampling, DrawsDependOnTheRunAloneNotOnTheOrderTheyAreMade) {
  const world::FieldSpec s = spec_of("  mission.speed: {uniform: [0.05, 0.15]}\n");
  std::map<long, std::string> forward, backward;
  for (long r = 0; r < 50; ++r) forward[r] = draw_values(s, 0, r)[0].value;
  for (long r = 49; r >= 0; --r) backward[r] = draw_values(s, 0, r)[0].value;
  EXPECT_EQ(forward, backward);
  std::set<std::string> distinct;
  for (const auto& [r, v] : forward) distinct.insert(v);
  EXPECT_EQ(distinct.size(), 50u);
  // Another spec seed draws other values.
  world::FieldSpec other = s;
  other.seed = 4;
  EXPECT_NE(draw_values(other, 0, 0)[0].value, forward[0]);
}

// 20 000 uniform draws: within the range, mean and variance those of U(a, b) to within
// five standard errors.
TEST(Sampling, UniformDrawsHaveTheUniformsMeanAndVariance) {
  const world::FieldSpec s = spec_of("  mission.speed: {uniform: [0.05, 0.15]}\n");
  constexpr int kN = 20000;
  double sum = 0, sum2 = 0;
  for (int r = 0; r < kN; ++r) {
    const double x = std::stod(draw_values(s, 0, r)[0].value);
    ASSERT_GE(x, 0.05);
    ASSERT_LT(x, 0.15);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / kN, var = sum2 / kN - mean * mean;
  const double sd = 0.1 / std::sqrt(12.0);  // of U(0.05, 0.15)
  EXPECT_NEAR(mean, 0.1, 5 * sd / std::sqrt(kN));
  // The variance of a sample variance of a uniform: (μ4 - σ⁴)/n with μ4 = 9σ⁴/5.
  EXPECT_NEAR(var, sd * sd, 5 * std::sqrt(0.8 * std::pow(sd, 4) / kN));
}

// A normal cut to [μ - σ, μ + 2σ]: every draw inside, and the fraction below μ that of the
// truncated normal, (Φ(0) - Φ(-1)) / (Φ(2) - Φ(-1)) = 0.3413 / 0.8186.
TEST(Sampling, CutNormalDrawsStayInTheirBoundsWithTheNormalsShape) {
  const world::FieldSpec s = spec_of(
      "  mission.avoidance.filter_tau: {normal: {mean: 1.0, stddev: 0.2, min: 0.8, max: 1.4}}\n");
  constexpr int kN = 20000;
  int below = 0;
  for (int r = 0; r < kN; ++r) {
    const double x = std::stod(draw_values(s, 0, r)[0].value);
    ASSERT_GE(x, 0.8);
    ASSERT_LE(x, 1.4);
    below += x < 1.0;
  }
  auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double p = (phi(0) - phi(-1)) / (phi(2) - phi(-1));
  EXPECT_NEAR(static_cast<double>(below) / kN, p, 5 * std::sqrt(p * (1 - p) / kN));
}

TEST(Sampling, ChoicesAreDrawnEvenly) {
  const world::FieldSpec s = spec_of("  mission.avoidance.criterion: {choice: [both, norm]}\n");
  constexpr int kN = 10000;
  int both = 0;
  for (int r = 0; r < kN; ++r) both += draw_values(s, 0, r)[0].value == "both";
  EXPECT_NEAR(static_cast<double>(both) / kN, 0.5, 5 * 0.5 / std::sqrt(kN));
}

// Two grid axes of 3 and 2 values: 6 points, each pair once, the last axis the fastest; the
// random value between them is drawn per run as usual.
TEST(Sampling, GridAxesSweepEveryCombinationOnce) {
  const world::FieldSpec s = spec_of(
      "  mission.speed: {grid: [0.05, 0.1, 0.15]}\n"
      "  mission.avoidance.norm_threshold_mv: {uniform: [0.5, 2]}\n"
      "  mission.avoidance.criterion: {grid: [both, norm]}\n");
  ASSERT_EQ(grid_points(s), 6);
  std::set<std::pair<std::string, std::string>> seen;
  for (long p = 0; p < 6; ++p) {
    const auto v = draw_values(s, p, 0);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0].key, "mission.speed");
    EXPECT_EQ(v[2].value, p % 2 == 0 ? "both" : "norm");
    seen.emplace(v[0].value, v[2].value);
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(draw_values(s, 0, 0)[0].value, "0.05");
  EXPECT_EQ(draw_values(s, 5, 0)[0].value, "0.15");
}

// 50 runs at a point: their latin-hypercube values fall one in each fiftieth of the range; at
// another point the slices are dealt to the runs in another order.
TEST(Sampling, LatinHypercubeRunsFillEverySliceOnce) {
  const world::FieldSpec s = spec_of(
      "  mission.avoidance.norm_threshold_mv: {latin_hypercube: [0.5, 3.0]}\n"
      "  mission.avoidance.criterion: {grid: [both, norm]}\n",
      50);
  std::vector<long> slice_of_run[2];
  for (long p = 0; p < 2; ++p) {
    std::set<long> slices;
    for (long r = 0; r < 50; ++r) {
      const double x = std::stod(draw_values(s, p, r)[0].value);
      ASSERT_GE(x, 0.5);
      ASSERT_LT(x, 3.0);
      const auto k = static_cast<long>(std::floor((x - 0.5) / 2.5 * 50));
      slices.insert(k);
      slice_of_run[p].push_back(k);
    }
    EXPECT_EQ(slices.size(), 50u) << "point " << p;
  }
  EXPECT_NE(slice_of_run[0], slice_of_run[1]);
}

}  // namespace
}  // namespace snookie::batch
