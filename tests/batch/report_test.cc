// The report's groups and counts, and the paired comparison, on rows made by hand: counts are
// checked by counting, rates by k/n, p-values by the binomial sums worked out below.
#include "batch/report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "batch/statistics.h"
#include "snookie/error.h"

namespace snookie::batch {
namespace {

RunRow row(long point, long run, const std::string& outcome, const std::string& drawn,
           const std::string& seed = "") {
  RunRow r;
  r.point = point;
  r.run = run;
  r.outcome = outcome;
  r.drawn = drawn;
  r.grid = "{}";
  r.seed = seed.empty() ? std::to_string(point * 100 + run) : seed;
  return r;
}

TEST(Report, PerPointCountsOutcomesAndTakesReachedAsSuccess) {
  std::vector<RunRow> rows = {row(0, 0, "ok", "{}"), row(0, 1, "collision", "{}"),
                              row(0, 2, "reached", "{}"), row(1, 0, "timeout", "{}")};
  rows[0].min_clearance = 0.1;
  rows[2].min_clearance = 0.3;
  rows[1].detection_distance = 0.25;
  const auto out = report(rows, {});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0]["point"], 0);
  EXPECT_EQ(out[0]["runs"], 3);
  EXPECT_EQ(out[0]["outcomes"]["collision"], 1);
  EXPECT_DOUBLE_EQ(out[0]["success_rate"]["rate"].get<double>(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(out[0]["collision_rate"]["rate"].get<double>(), 1.0 / 3);
  const Interval ci = wilson_interval(2, 3);
  EXPECT_DOUBLE_EQ(out[0]["success_rate"]["wilson95"][0].get<double>(), ci.low);
  EXPECT_DOUBLE_EQ(out[0]["min_clearance_m"]["median"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(out[0]["detection_distance_m"]["median"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(out[1]["success_rate"]["rate"].get<double>(), 0.0);  // a timeout fails
  EXPECT_FALSE(out[1].contains("min_clearance_m"));
}

// False detections per minute: all of a group's false detections over all its simulated time.
TEST(Report, FalseDetectionsPerMinuteAreOverTheGroupsSimulatedTime) {
  std::vector<RunRow> rows = {row(0, 0, "ok", "{}"), row(0, 1, "ok", "{}")};
  rows[0].simulated_s = 120;
  rows[0].false_detections = 3;
  rows[1].simulated_s = 60;
  rows[1].false_detections = 0;
  const auto out = report(rows, {});
  EXPECT_EQ(out[0]["false_detections"], 3);
  EXPECT_DOUBLE_EQ(out[0]["false_detections_per_minute"].get<double>(), 1.0);  // 3 in 3 min
}

TEST(Report, ByGroupsOnDrawnValuesAndBinsNumbersWithManyValues) {
  std::vector<RunRow> rows;
  // Speeds 0.0, 0.1, ..., 1.1 (12 values) by criterion; the runs at speed >= 0.6 collide.
  for (int i = 0; i < 12; ++i) {
    for (const char* c : {"both", "norm"}) {
      const std::string speed = std::to_string(i / 10.0);
      rows.push_back(row(0, static_cast<long>(rows.size()), i >= 6 ? "collision" : "ok",
                         "{\"speed\": \"" + speed + "\", \"criterion\": \"" + c + "\"}"));
    }
  }
  const auto by_criterion = report(rows, {"criterion"});
  ASSERT_EQ(by_criterion.size(), 2u);
  EXPECT_EQ(by_criterion[0]["group"]["criterion"], "both");
  EXPECT_EQ(by_criterion[0]["runs"], 12);
  EXPECT_DOUBLE_EQ(by_criterion[0]["success_rate"]["rate"].get<double>(), 0.5);
  // 12 distinct speeds, 4 bins of [0, 1.1]: widths 0.275; 0-0.2 | 0.3-0.5 | 0.6-0.8 | 0.9-1.1.
  const auto binned = report(rows, {"speed"}, 4);
  ASSERT_EQ(binned.size(), 4u);
  EXPECT_DOUBLE_EQ(binned[0]["group"]["speed"]["from"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(binned[3]["group"]["speed"]["to"].get<double>(), 1.1);
  const long runs[4] = {6, 6, 6, 6};
  const double success[4] = {1, 1, 0, 0};
  for (int b = 0; b < 4; ++b) {
    EXPECT_EQ(binned[b]["runs"], runs[b]) << b;
    EXPECT_DOUBLE_EQ(binned[b]["success_rate"]["rate"].get<double>(), success[b]) << b;
  }
  // With bins enough for every value, each value is its own group.
  EXPECT_EQ(report(rows, {"speed"}, 12).size(), 12u);
  EXPECT_EQ(report(rows, {"speed", "criterion"}, 4).size(), 8u);
  try {
    (void)report(rows, {"colour"});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--by");
    EXPECT_NE(e.message().find("no run drew 'colour'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("speed, criterion"), std::string::npos) << e.what();
  }
}

TEST(Report, ComparePairsRunsAndTestsTheDiscordantOnesExactly) {
  // 20 pairs: both succeed in 8, only A in 1, only B in 6, neither in 5. McNemar's exact
  // p for (1, 6): 2·(1 + 7)/2^7 = 0.125.
  std::vector<RunRow> a, b;
  const char* kinds[] = {"both", "a", "b", "neither"};
  const int counts[] = {8, 1, 6, 5};
  long run = 0;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < counts[k]; ++i, ++run) {
      const std::string kind = kinds[k];
      const long point = run % 2;
      a.push_back(row(point, run, kind == "both" || kind == "a" ? "ok" : "collision", "{}"));
      b.push_back(row(point, run, kind == "both" || kind == "b" ? "reached" : "timeout", "{}"));
    }
  }
  b.push_back(row(5, 0, "ok", "{}"));  // in B only: not paired
  const auto out = compare(a, b);
  EXPECT_EQ(out["all"]["pairs"], 20);
  EXPECT_EQ(out["all"]["both_succeed"], 8);
  EXPECT_EQ(out["all"]["only_a_succeeds"], 1);
  EXPECT_EQ(out["all"]["only_b_succeeds"], 6);
  EXPECT_EQ(out["all"]["neither"], 5);
  EXPECT_DOUBLE_EQ(out["all"]["a_success_rate"]["rate"].get<double>(), 9.0 / 20);
  EXPECT_DOUBLE_EQ(out["all"]["b_success_rate"]["rate"].get<double>(), 14.0 / 20);
  EXPECT_NEAR(out["all"]["mcnemar_exact_p"].get<double>(), 0.125, 1e-12);
  ASSERT_EQ(out["points"].size(), 2u);
  EXPECT_EQ(out["points"][0]["pairs"].get<long>() + out["points"][1]["pairs"].get<long>(), 20);

  // Other seeds are other fields: refused.
  b[3].seed = "ffff";
  EXPECT_THROW((void)compare(a, b), Error);
  EXPECT_THROW((void)compare(a, {row(9, 9, "ok", "{}")}), Error);
}

}  // namespace
}  // namespace snookie::batch
