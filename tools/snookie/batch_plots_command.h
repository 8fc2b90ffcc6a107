// The plots of `snookie batch report --plots DIR` (built with rendering).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/results_store.h"
#include "batch/run_row.h"

namespace snookie::cli {

// success_rate.png (the success rate against the report's first numeric key, one line per
// group of the other keys; skipped without one) and failures.png (the failed runs' first
// contacts from above) in `dir`, which is created. Throws snookie::Error.
void write_batch_plots(const nlohmann::ordered_json& report, const std::vector<std::string>& by,
                       const std::vector<batch::RunRow>& rows, const batch::BatchInfo& info,
                       const std::string& dir);

}  // namespace snookie::cli
