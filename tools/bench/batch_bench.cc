// Batch evaluation's costs: one run of a field spec (its world built from the spec's text, the
// values drawn, then the Fig. 9 simulation), to be read against BM_Fig9ClosedLoop (the same
// simulation of a model loaded once); and the pool's runs per second with one and two jobs.
#include <benchmark/benchmark.h>

#include <string>

#include "batch/batch_run.h"
#include "batch/generators.h"
#include "world/field_spec.h"
#include "world/world_file.h"

namespace {

snookie::world::FieldSpec fig9_spec() {
  return snookie::world::parse_field_spec(
      "base: fig9_wall45.yaml\nruns_per_point: 16\nvary:\n"
      "  mission.avoidance.norm_threshold_mv: {uniform: [0.9, 1.1]}\n",
      "bench.yaml", SNOOKIE_WORLDS_DIR);
}

void BM_BatchRunOne(benchmark::State& state) {
  const snookie::world::FieldSpec spec = fig9_spec();
  long run = 0;
  for (auto _ : state) {
    const snookie::batch::RunRow row = snookie::batch::run_one(spec, 0, run++ % 16);
    benchmark::DoNotOptimize(row.min_clearance);
  }
}
BENCHMARK(BM_BatchRunOne)->Unit(benchmark::kMillisecond);

// A generated field's own cost per run: the piles of worlds/fields/cylinder_forest.yaml (12
// vertical cylinders, placed by rejection), then the world with them loaded; to be read
// against BM_BatchRunOne (no generator) and the forest's 90 s run.
void BM_GenerateForest(benchmark::State& state) {
  const snookie::world::FieldSpec spec = snookie::world::load_field_spec(
      std::string(SNOOKIE_WORLDS_DIR) + "/fields/cylinder_forest.yaml");
  long run = 0;
  for (auto _ : state) {
    const auto values = snookie::batch::run_overrides(spec, 0, run++);
    if (state.range(0)) {
      const snookie::model::Model m =
          snookie::world::load_world_string(spec.base_world, spec.base_name, spec.base_dir, values);
      benchmark::DoNotOptimize(m.obstacles.size());
    }
    benchmark::DoNotOptimize(values.size());
  }
}
BENCHMARK(BM_GenerateForest)->Arg(0)->Arg(1)->ArgName("load")->Unit(benchmark::kMicrosecond);

// 16 runs of 15 s on `jobs` threads; runs_per_s counts them.
void BM_BatchPool(benchmark::State& state) {
  const snookie::world::FieldSpec spec = fig9_spec();
  snookie::batch::BatchOptions o;
  o.jobs = static_cast<int>(state.range(0));
  long rows = 0;
  for (auto _ : state) {
    snookie::batch::run_batch(spec, o, {}, [&](const snookie::batch::RunRow&) { ++rows; });
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchPool)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("jobs")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
