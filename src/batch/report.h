// What `snookie batch report` says of a batch's rows (docs/batch.md, "Report"): outcome rates
// with Wilson intervals and quantiles, per grid point or grouped by drawn values; and two
// batches on the same seeds compared pair by pair with McNemar's exact test.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/run_row.h"

namespace snookie::batch {

// A run succeeded: no contact for the whole run (`ok`), or the goal reached without contact.
bool succeeded(const RunRow& row);

// One entry per group, in order: per grid point without `by` ({"point", "grid", ...}), else
// per combination of the drawn values of the keys in `by` ({"group": {key: value}, ...}),
// where a key whose values are all numbers and more than `bins` distinct is binned into `bins`
// equal slices of its range ({key: {"from": a, "to": b}}). Each entry: "runs", "outcomes"
// (counts), "success_rate" and "collision_rate" ({"rate", "wilson95": [low, high]}), and
// quantiles (q10, median, q90) of "min_clearance_m" and "detection_distance_m" where any run
// has them. Throws snookie::Error for a key no row drew.
nlohmann::ordered_json report(const std::vector<RunRow>& rows, const std::vector<std::string>& by,
                              int bins = 10);

// Pairs the rows of `a` and `b` by (point, run) (their seeds must agree: the same field, two
// controllers), counts the four kinds of pair by success, and gives McNemar's exact p-value of
// the discordant ones, overall ("all") and per grid point ("points"). Throws snookie::Error
// when a pair's seeds differ or no run is in both.
nlohmann::ordered_json compare(const std::vector<RunRow>& a, const std::vector<RunRow>& b);

}  // namespace snookie::batch
