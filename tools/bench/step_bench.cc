// Cost of one physics step and the real-time factor of whole runs (Google Benchmark).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "sim/stages.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace {

using snookie::model::Model;

// Snookie cruising among ten primitive obstacles (walls, boxes, cylinders, spheres), none
// touching, under an open-loop thrust schedule.
Model ten_obstacle_model() {
  const std::string yaml = R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 10, velocity: [0.3, 0, 0]}
obstacles:
  - {name: w1, type: wall, point: [0, 0, -10], normal: [0, 0, 1]}
  - {name: w2, type: wall, point: [0, 20, 0], normal: [0, -1, 0]}
  - {name: w3, type: wall, point: [40, 0, 0], normal: [-1, 0, 0]}
  - {name: b1, type: box, center: [3, -2, -2], size: [1, 1, 1], rotation_deg: [0, 0, 30]}
  - {name: b2, type: box, center: [6, 3, -3], size: [0.5, 2, 1]}
  - {name: c1, type: cylinder, center: [2, 2, -2], axis: [0, 0, 1], radius: 0.045, length: 4}
  - {name: c2, type: cylinder, center: [5, -3, -2], axis: [1, 0, 0], radius: 0.3, length: 2}
  - {name: c3, type: cylinder, center: [8, 1, -2], axis: [0, 1, 1], radius: 0.2, length: 1}
  - {name: s1, type: sphere, center: [4, 1.5, -1], radius: 0.4}
  - {name: s2, type: sphere, center: [7, -1.5, -4], radius: 0.6}
simulation: {duration: 60, dt: 0.001}
output: {record_interval: 1.0e9}   # records only the start
schedule:
  - {t: 0, surge: 3.0, yaw: 0.05}
  - {t: 30, surge: 3.0, yaw: -0.05, heave: 0.3}
)";
  return snookie::world::load_world_string(yaml, "<bench>", SNOOKIE_WORLDS_DIR);
}

// Steps of `m` from its start, begun again (outside the timing) after `steps`; us_per_step
// reports the cost of one.
void time_steps(benchmark::State& state, const Model& m, long steps) {
  snookie::sim::Data d = snookie::sim::make_data(m);
  for (auto _ : state) {
    snookie::sim::step(m, d);
    if (d.step_count >= steps || d.done) {
      state.PauseTiming();
      d = snookie::sim::make_data(m);
      state.ResumeTiming();
    }
  }
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One 1 ms physics step (hull + 10 obstacles), recording off.
void BM_Step(benchmark::State& state) {
  time_steps(state, ten_obstacle_model(), 50000);  // 50 s: the hull stays inside the field
}
BENCHMARK(BM_Step);

// Stages 1-3 alone (obstacles near the nose, flow at 8 sensors, thermistors) among the 10
// obstacles; arguments: integrator (0 fast, 1 paper), obstacle range [m] (1 is the default;
// 5 puts 4 obstacles in range, each adding a mirror image per sensor) and flow model (0 mirror,
// 1 exact).
void BM_SensorStage(benchmark::State& state) {
  Model m = ten_obstacle_model();
  m.sensors.flow = snookie::flow::make_flow_model(state.range(2) ? "exact" : "mirror");
  m.sensors.integrator =
      state.range(0) ? snookie::SensorIntegrator::kPaper : snookie::SensorIntegrator::kFast;
  m.sensors.obstacle_range = static_cast<double>(state.range(1));
  snookie::sim::Data d = snookie::sim::make_data(m);
  for (auto _ : state) {
    snookie::sim::find_nearby_obstacles(m, d);
    snookie::sim::compute_sensor_flow(m, d);
    snookie::sim::update_sensors(m, d);
    benchmark::DoNotOptimize(d.sensor_voltage.data());
  }
  state.counters["nearby"] = static_cast<double>(d.nearby.size());
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SensorStage)
    ->ArgsProduct({{0, 1}, {1, 5}, {0, 1}})
    ->ArgNames({"paper", "range_m", "exact"});

// One step of the open-loop manoeuvre in open water, with the paper's drag (strip:0) or with
// cross-flow drag by strip theory (strip:1): what the option costs.
void BM_ManoeuvreStep(benchmark::State& state) {
  const std::vector<snookie::world::Override> strip = {
      {"vehicle.overrides.drag.strip_theory", state.range(0) ? "true" : "false"}};
  const Model m = snookie::world::load_world(
      std::string(SNOOKIE_WORLDS_DIR) + "/open_loop_manoeuvre.yaml", strip);
  time_steps(state, m, 10000);
}
BENCHMARK(BM_ManoeuvreStep)->Arg(0)->Arg(1)->ArgName("strip");

// Stage 2 alone (the flow along the 8 sensors) near one wall, by flow model (0 mirror, 1 exact,
// tabulated) and gap from the nose to the wall [mm], the nose moving obliquely at 0.2 m/s.
void BM_SensorFlow(benchmark::State& state) {
  const std::string yaml = std::string(R"(
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 30, velocity: [0.2, 0, 0]}
sensors: {obstacle_range: 2.0, flow_model: )") +
                           (state.range(0) ? "exact" : "mirror") + R"(}
obstacles:
  - {name: wall, type: wall, point: [X, 0, 0], normal: [-1, 0, 0]}
simulation: {duration: 1, dt: 0.001}
)";
  // The wall's x: the nose's centre plus its radius plus the gap, the hull's length ahead.
  const Model probe = snookie::world::load_world_string(
      std::string(yaml).replace(yaml.find('X'), 1, "100"), "<bench>", SNOOKIE_WORLDS_DIR);
  snookie::sim::Data d0 = snookie::sim::make_data(probe);
  snookie::sim::find_nearby_obstacles(probe, d0);
  const double x = d0.p_WN.x() + probe.vehicle.params.radius + state.range(1) * 1e-3;
  Model m = snookie::world::load_world_string(
      std::string(yaml).replace(yaml.find('X'), 1, std::to_string(x)), "<bench>",
      SNOOKIE_WORLDS_DIR);
  snookie::sim::Data d = snookie::sim::make_data(m);
  snookie::sim::find_nearby_obstacles(m, d);
  for (auto _ : state) {
    snookie::sim::compute_sensor_flow(m, d);
    benchmark::DoNotOptimize(d.sensor_speed.data());
  }
  state.counters["nearby"] = static_cast<double>(d.nearby.size());
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SensorFlow)->ArgsProduct({{0, 1}, {10, 100, 1000}})->ArgNames({"exact", "gap_mm"});

// One step without the lateral line (the vehicle's sensors removed): hull, 10 obstacles, Bullet.
void BM_StepWithoutSensors(benchmark::State& state) {
  Model m = ten_obstacle_model();
  snookie::model::VehicleParams p = m.vehicle.params;
  p.sensors.clear();
  snookie::model::finalize(m, p);
  snookie::sim::Data d = snookie::sim::make_data(m);
  for (auto _ : state) snookie::sim::step(m, d);
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StepWithoutSensors);

// Runs m from its start to its end in every iteration; real_time_factor = simulated / wall
// seconds.
void run_whole(benchmark::State& state, const Model& m) {
  for (auto _ : state) {
    snookie::sim::Data d = snookie::sim::make_data(m);
    snookie::sim::run(m, d);
    benchmark::DoNotOptimize(d.p_WB);
    benchmark::DoNotOptimize(d.outcome.min_clearance);
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      m.sim.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// A 60 s open-loop run among the 10 obstacles; real_time_factor = simulated / wall seconds.
void BM_Run60s(benchmark::State& state) {
  Model m = ten_obstacle_model();
  m.sensors.integrator =
      state.range(0) ? snookie::SensorIntegrator::kPaper : snookie::SensorIntegrator::kFast;
  m.sim.record_interval = 0.01;
  m.sim.duration = 60;
  run_whole(state, m);
}
BENCHMARK(BM_Run60s)->Arg(0)->Arg(1)->ArgName("paper")->Unit(benchmark::kMillisecond);

// The closed-loop Fig. 9 run (15 s: autopilot, lateral line, wall avoidance) with fast (0) and
// paper (1) sensor integration; real_time_factor = simulated / wall seconds.
void BM_Fig9ClosedLoop(benchmark::State& state) {
  Model m = snookie::world::load_world(std::string(SNOOKIE_WORLDS_DIR) + "/fig9_wall45.yaml");
  m.sensors.integrator =
      state.range(0) ? snookie::SensorIntegrator::kPaper : snookie::SensorIntegrator::kFast;
  run_whole(state, m);
}
BENCHMARK(BM_Fig9ClosedLoop)->Arg(0)->Arg(1)->ArgName("paper")->Unit(benchmark::kMillisecond);

// The step-size study's cost (docs/physics.md): the closed-loop Fig. 9 run (fig9_wall45) and
// the open-loop manoeuvre (open_loop_manoeuvre) at dt = 1, 2, 5, 10 ms with fast (0) or paper
// (1) sensors; us_per_simulated_s is the cost of a simulated second (compare within one run).
void dt_study(benchmark::State& state, const char* world) {
  Model m = snookie::world::load_world(std::string(SNOOKIE_WORLDS_DIR) + "/" + world);
  m.sim.dt = 1e-3 * static_cast<double>(state.range(0));
  m.sensors.integrator =
      state.range(1) ? snookie::SensorIntegrator::kPaper : snookie::SensorIntegrator::kFast;
  run_whole(state, m);
  state.counters["us_per_simulated_s"] =
      benchmark::Counter(m.sim.duration * static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_DtStudyFig9(benchmark::State& state) { dt_study(state, "fig9_wall45.yaml"); }
void BM_DtStudyManoeuvre(benchmark::State& state) { dt_study(state, "open_loop_manoeuvre.yaml"); }
BENCHMARK(BM_DtStudyFig9)
    ->ArgsProduct({{1, 2, 5, 10}, {0, 1}})
    ->ArgNames({"dt_ms", "paper"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DtStudyManoeuvre)
    ->ArgsProduct({{1, 2, 5, 10}, {0, 1}})
    ->ArgNames({"dt_ms", "paper"})
    ->Unit(benchmark::kMillisecond);

// 10 s of the closed-loop rocks run (five triangle meshes and a floor): what the hull-clearance
// query at each controller tick costs once obstacles are meshes; real_time_factor as above.
void BM_RocksClosedLoop(benchmark::State& state) {
  Model m = snookie::world::load_world(std::string(SNOOKIE_WORLDS_DIR) + "/rocks.yaml");
  m.sim.duration = 10;
  run_whole(state, m);
}
BENCHMARK(BM_RocksClosedLoop)->Unit(benchmark::kMillisecond);

// A forest of n vertical cylinders (radius 0.1 m) about 1 m apart (a jittered square grid
// ahead of the start, the nearest 1.5 m away), the Fig. 9 mission with the norm criterion: the
// world of the large-worlds measurements.
std::string forest_yaml(long n) {
  std::string yaml =
      "vehicle: {file: vehicles/snookie.yaml}\n"
      "start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}\n"
      "mission: {speed: 0.1, depth: 2, avoidance: {criterion: norm}}\n"
      "simulation: {duration: 1.0e6, dt: 0.001}\n"
      "output: {record_interval: 1.0e9}\n"
      "obstacles:\n";
  const long side = static_cast<long>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::uint64_t h = 12345;
  auto jitter = [&] {  // a fixed pseudo-random sequence in [-0.3, 0.3]
    h = h * 6364136223846793005ULL + 1442695040888963407ULL;
    return 0.6 * (static_cast<double>(h >> 11) * 0x1.0p-53) - 0.3;
  };
  for (long k = 0; k < n; ++k) {
    const double x = 1.5 + static_cast<double>(k / side) + jitter();
    const double y = static_cast<double>(k % side) - 0.5 * static_cast<double>(side) + jitter();
    char line[160];
    std::snprintf(line, sizeof line,
                  "  - {name: c%ld, type: cylinder, center: [%.6f, %.6f, -2], axis: [0, 0, 1], "
                  "radius: 0.1, length: 4}\n",
                  k, x, y);
    yaml += line;
  }
  return yaml;
}

// One closed-loop step (sensors on, the autopilot with avoidance) among n cylinders; the run
// starts again every 20 s so that the hull stays in the forest. index:0 drops the model's
// obstacle index, so that every stage and Bullet take every obstacle (as before it): the
// paired comparison in one run.
void BM_StepForest(benchmark::State& state) {
  Model m = snookie::world::load_world_string(forest_yaml(state.range(0)), "<forest>",
                                              SNOOKIE_WORLDS_DIR);
  if (state.range(1) == 0) m.obstacle_index.reset();
  time_steps(state, m, 20000);
}
BENCHMARK(BM_StepForest)
    ->ArgsProduct({{10, 100, 1000, 10000, 100000}, {0, 1}})
    ->ArgNames({"N", "index"});

// Loading that forest's world file (YAML text to Model).
void BM_LoadForest(benchmark::State& state) {
  const std::string yaml = forest_yaml(state.range(0));
  for (auto _ : state) {
    const Model m = snookie::world::load_world_string(yaml, "<forest>", SNOOKIE_WORLDS_DIR);
    benchmark::DoNotOptimize(m.obstacles.size());
  }
}
BENCHMARK(BM_LoadForest)
    ->RangeMultiplier(10)
    ->Range(10, 100000)
    ->ArgName("N")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
