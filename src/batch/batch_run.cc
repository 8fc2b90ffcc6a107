#include "batch/batch_run.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "batch/generators.h"
#include "batch/sampling.h"
#include "math/rotation.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace snookie::batch {
namespace {

std::string hex(std::uint64_t x) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

}  // namespace

void fill_outcome(RunRow& row, const Outcome& o, double simulated_s) {
  row.outcome = result_name(o.result);
  if (o.result == Result::kDiverged) row.error = o.diverged_reason;
  if (o.first_contact) {
    row.contact_time = o.first_contact->time;
    row.contact_obstacle = o.first_contact->obstacle;
    row.contact_x = o.first_contact->point[0];
    row.contact_y = o.first_contact->point[1];
    row.contact_z = o.first_contact->point[2];
  }
  for (const AvoidanceEvent& e : o.events) {
    if (e.phase != Phase::kReverse) continue;  // a reverse is a detection
    ++row.detections;
    if (!std::isfinite(e.obstacle_distance)) ++row.false_detections;  // nothing in range
  }
  for (const AvoidanceEvent& e : o.events) {
    if (e.phase != Phase::kReverse) continue;  // the first reverse is the detection
    row.detection_time = e.time;
    const double norm = std::hypot(e.true_direction[0], e.true_direction[1], e.true_direction[2]);
    if (norm > 0) row.angle_error_deg = math::rad_to_deg(e.angle_error);
    if (std::isfinite(e.obstacle_distance)) row.detection_distance = e.obstacle_distance;
    break;
  }
  if (std::isfinite(o.min_clearance)) row.min_clearance = o.min_clearance;
  row.path_length = o.distance_travelled;
  row.goal_time = o.goal_time;
  row.simulated_s = simulated_s;
}

RunRow run_one(const world::FieldSpec& spec, long point, long run) {
  const auto start = std::chrono::steady_clock::now();
  RunRow row;
  row.point = point;
  row.run = run;
  row.seed = hex(run_seed(spec.seed, point, run));
  try {
    const RunValues v = run_values(spec, point, run);
    const std::vector<world::Override>& values = v.overrides;
    nlohmann::ordered_json drawn = nlohmann::ordered_json::object();
    nlohmann::ordered_json grid = nlohmann::ordered_json::object();
    for (const world::Override& d : v.drawn) drawn[d.key] = d.value;
    for (size_t i = 0; i < spec.vary.size(); ++i) {
      if (spec.vary[i].distribution.kind == world::Distribution::Kind::kGrid)
        grid[values[i].key] = values[i].value;
    }
    row.drawn = drawn.dump();
    row.grid = grid.dump();
    const model::Model m =
        world::load_world_string(spec.base_world, spec.base_name, spec.base_dir, values);
    sim::Data d = sim::make_data(m);
    sim::run(m, d);
    fill_outcome(row, d.outcome, d.t);
  } catch (const std::exception& e) {
    row.outcome = "error";
    row.error = e.what();
  }
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

bool in_shard(const BatchOptions& options, long runs_per_point, long point, long run) {
  return (point * runs_per_point + run) % options.shards == options.shard;
}

void run_batch(const world::FieldSpec& given, const BatchOptions& options,
               const std::set<std::pair<long, long>>& done,
               const std::function<void(const RunRow&)>& write,
               const std::function<void(long, long)>& progress) {
  // The runs per point in force stratify the latin hypercube's draws.
  world::FieldSpec spec = given;
  if (options.runs_per_point > 0) spec.runs_per_point = options.runs_per_point;
  const long per_point = spec.runs_per_point;
  std::vector<std::pair<long, long>> todo;
  const long points = grid_points(spec);
  for (long p = 0; p < points; ++p) {
    for (long r = 0; r < per_point; ++r) {
      if (!done.count({p, r}) && in_shard(options, per_point, p, r)) todo.emplace_back(p, r);
    }
  }
  const long total = static_cast<long>(todo.size());
  std::atomic<long> next{0};
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<RunRow> finished;
  int running = std::max(1, options.jobs);
  auto worker = [&] {
    for (long i = next++; i < total; i = next++) {
      RunRow row =
          run_one(spec, todo[static_cast<size_t>(i)].first, todo[static_cast<size_t>(i)].second);
      std::lock_guard<std::mutex> lock(mutex);
      finished.push_back(std::move(row));
      ready.notify_one();
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    ready.notify_one();
  };
  std::vector<std::thread> threads;
  const int jobs = running;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);

  long written = 0;
  auto last_report = std::chrono::steady_clock::now();
  std::exception_ptr failure;
  const TakeRun take = [&](long& point, long& run) {
    const long i = next++;
    if (i >= total) return false;
    point = todo[static_cast<size_t>(i)].first;
    run = todo[static_cast<size_t>(i)].second;
    return true;
  };
  std::deque<RunRow> theirs;
  const DeliverRow deliver = [&](RunRow row) { theirs.push_back(std::move(row)); };
  const auto wait = options.remote ? std::chrono::milliseconds(1) : std::chrono::milliseconds(1000);
  while (true) {
    std::unique_lock<std::mutex> lock(mutex);
    // With other processes out, wait the millisecond even when the local threads are done.
    ready.wait_for(lock, wait,
                   [&] { return !finished.empty() || (running == 0 && !options.remote); });
    std::deque<RunRow> batch;
    batch.swap(finished);
    lock.unlock();
    const bool remote_busy = options.remote && options.remote(take, deliver);
    for (RunRow& row : theirs) batch.push_back(std::move(row));
    theirs.clear();
    lock.lock();
    const bool over = running == 0 && finished.empty() && batch.empty() && !remote_busy;
    lock.unlock();
    for (const RunRow& row : batch) {
      if (failure) break;
      try {
        write(row);
        ++written;
      } catch (...) {
        failure = std::current_exception();
        next = total;  // the workers take no more runs
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (progress && (now - last_report >= std::chrono::seconds(1) || over)) {
      progress(written, total);
      last_report = now;
    }
    if (over) break;
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace snookie::batch
