// `snookie batch run SPEC -o RESULTS.sqlite` and `snookie batch report RESULTS.sqlite`:
// evaluation over many worlds drawn from a field spec (docs/batch.md).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "batch/batch_run.h"
#include "batch/generators.h"
#include "batch/report.h"
#include "batch/results_store.h"
#include "batch/sampling.h"
#include "batch/statistics.h"
#include "batch_plots_command.h"
#include "command_support.h"
#include "commands.h"
#include "io/digest.h"
#include "mpi_batch.h"
#include "snookie/error.h"
#include "snookie/simulation.h"
#include "snookie/version.h"
#include "snookie/world.h"
#include "world/field_spec.h"

namespace snookie::cli {
namespace {

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

void add_batch_options(CLI::App& app, BatchOptions& o) {
  app.require_subcommand(1);
  CLI::App* run = app.add_subcommand("run", "Run every world a field spec draws");
  run->add_option("spec", o.spec, "Field spec (YAML, docs/batch.md)")->required();
  run->add_option("-o,--out", o.results, "Results file to write (SQLite)")->required();
  run->add_option("--runs", o.runs, "Runs per grid point (default: the spec's runs_per_point)")
      ->check(CLI::PositiveNumber);
  run->add_option("--jobs", o.jobs, "Threads (default: the machine's cores)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--resume", o.resume, "Go on with an existing results file of the same spec");
  run->add_option("--shard", o.shard,
                  "Run only shard I of N (0 <= I < N), into a file of its own; see batch merge");
  CLI::App* report = app.add_subcommand("report", "Success rates with intervals, per grid point");
  report->add_option("results", o.results, "Results file (SQLite)");
  report->add_option("--by", o.by, "Group by these drawn values instead of the grid point");
  report->add_option("--bins", o.bins, "Bins of a numeric --by key with more values (default 10)")
      ->check(CLI::Range(1, 1000));
  report
      ->add_option("--compare", o.compare,
                   "Two results files on the same seeds: paired success, McNemar's exact test")
      ->expected(2);
  report->add_flag("--json", o.json, "Print JSON instead of a table");
  report->add_option("--plots", o.plots, "Also write success_rate.png and failures.png here");
  CLI::App* replay =
      app.add_subcommand("replay", "Run one run of a batch again from its results file");
  replay->add_option("results", o.results, "Results file (SQLite)")->required();
  replay->add_option("point", o.point, "Grid point")->required()->check(CLI::NonNegativeNumber);
  replay->add_option("run", o.run_index, "Run index at that point")
      ->required()
      ->check(CLI::NonNegativeNumber);
  replay->add_option("-o,--out", o.out_dir, "Also write the run folder here");
  replay->add_flag(
      "--render", o.render,
      "Also write its pictures and video into that folder (views, path, dashboard, mp4)");
  CLI::App* exporter = app.add_subcommand("export", "Every run of a batch as CSV on stdout");
  exporter->add_option("results", o.results, "Results file (SQLite)")->required();
  exporter->add_flag("--csv", o.csv, "As CSV (the one format so far)")->required();
  CLI::App* merge =
      app.add_subcommand("merge", "Join the results files of a batch's shards into one file");
  merge->add_option("-o,--out", o.results, "Results file to write (SQLite)")->required();
  merge->add_option("inputs", o.inputs, "The shards' results files")->required();
  o.merge = merge;
  o.run = run;
  o.report = report;
  o.replay = replay;
  o.export_ = exporter;
}

// "I/N" with 0 <= I < N.
std::pair<long, long> parse_shard(const std::string& text) {
  long i = -1, n = 0;
  char tail = 0;
  if (text.empty()) return {0, 1};
  if (std::sscanf(text.c_str(), "%ld/%ld%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n) {
    throw Error("<options>", 0, 0, "--shard", "expected I/N with 0 <= I < N; got '" + text + "'");
  }
  return {i, n};
}

int batch_run_command(const BatchOptions& o) {
#ifdef SNOOKIE_HAVE_MPI
  std::optional<mpi::Session> session;
  if (mpi::launched()) session.emplace();
  const bool worker = session && session->rank() != 0;
  const bool ranks = session && session->size() > 1;
#else
  [[maybe_unused]] const bool worker = false, ranks = false;
  if (mpi::launched()) {
    spdlog::error("started by mpirun, but this snookie was built without MPI (SNOOKIE_MPI)");
    return kUsageError;
  }
#endif
  try {
    const world::FieldSpec spec = world::load_field_spec(o.spec);
    const std::string sha = io::sha256_hex(spec.text);
#ifdef SNOOKIE_HAVE_MPI
    if (worker) {
      mpi::serve_runs(spec, sha);
      return 0;
    }
#endif
    batch::try_generators(spec);
    const auto [shard, shards] = parse_shard(o.shard);
    long per_point = o.runs > 0 ? o.runs : spec.runs_per_point;
    std::optional<batch::ResultsStore> opened;
    if (o.resume) {
      opened.emplace(batch::ResultsStore::resume(o.results, sha));
      const batch::BatchInfo info = opened->info();
      if (o.runs == 0) per_point = info.runs_per_point;  // as the batch began
      if (info.shard != shard || info.shards != shards) {
        throw Error("<options>", 0, 0, "--shard",
                    "'" + o.results + "' holds shard " + std::to_string(info.shard) + "/" +
                        std::to_string(info.shards) + "; expected the same --shard to resume");
      }
    } else {
      batch::BatchInfo info;
      info.spec = spec.text;
      info.spec_sha256 = sha;
      info.version = version();
      info.revision = revision();
      info.started = now_utc();
      info.grid_points = batch::grid_points(spec);
      info.runs_per_point = per_point;
      info.base_world = spec.base_world;
      info.base_name = spec.base_name;
      // A bare file name's directory is empty, which std::filesystem::absolute refuses.
      auto absolute_dir = [](std::filesystem::path dir) {
        return std::filesystem::absolute(dir.empty() ? "." : dir).string();
      };
      info.base_dir = absolute_dir(spec.base_dir);
      info.spec_dir = absolute_dir(std::filesystem::path(o.spec).parent_path());
      info.drawn_keys = batch::drawn_keys(spec);
      info.shard = shard;
      info.shards = shards;
      opened.emplace(batch::ResultsStore::create(o.results, info));
    }
    batch::ResultsStore& store = *opened;
    // Under mpirun, one thread per rank unless told otherwise: start a rank per core.
    const int jobs = o.jobs > 0 ? o.jobs
                     : ranks    ? 1
                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const auto start = std::chrono::steady_clock::now();
    long ok = 0, written = 0;
    batch::BatchOptions options;
    options.runs_per_point = per_point;
    options.jobs = jobs;
    options.shard = shard;
    options.shards = shards;
#ifdef SNOOKIE_HAVE_MPI
    if (ranks) options.remote = mpi::coordinator(*session, sha, per_point);
#endif
    batch::run_batch(
        spec, options, store.finished(),
        [&](const batch::RunRow& row) {
          store.write(row);
          ++written;
          ok += batch::succeeded(row) ? 1 : 0;
        },
        [&](long done, long total) {
          const double s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          const double rate = s > 0 ? static_cast<double>(done) / s : 0;
          const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0;
          spdlog::info("batch: {}/{} runs, {:.2f} runs/s, ETA {:.0f} s, success {:.1f}%", done,
                       total, rate, eta, done > 0 ? 100.0 * static_cast<double>(ok) / done : 0.0);
        });
    spdlog::info("batch: {} runs written to {}", written, o.results);
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
#ifdef SNOOKIE_HAVE_MPI
    if (ranks) session->abort(kUsageError);  // the other ranks would wait for rank 0
#endif
    return kUsageError;
  }
}

// Joins shards: every input must hold a shard of the same batch (spec, runs per point), no run
// may be in two of them; the output has every row and says what is missing.
int batch_merge_command(const BatchOptions& o) {
  try {
    std::vector<batch::ResultsStore> inputs;
    for (const std::string& file : o.inputs) inputs.push_back(batch::ResultsStore::open(file));
    batch::BatchInfo info = inputs.front().info();
    std::set<long> shards;
    for (size_t i = 0; i < inputs.size(); ++i) {
      const batch::BatchInfo other = inputs[i].info();
      if (other.spec_sha256 != info.spec_sha256 || other.runs_per_point != info.runs_per_point ||
          other.shards != info.shards) {
        throw Error(o.inputs[i], 0, 0, "",
                    "holds another batch than '" + o.inputs.front() +
                        "' (spec, runs per point or shard count); expected shards of one batch");
      }
      if (!shards.insert(other.shard).second) {
        throw Error(o.inputs[i], 0, 0, "",
                    "shard " + std::to_string(other.shard) + "/" + std::to_string(other.shards) +
                        " given twice");
      }
    }
    std::map<std::pair<long, long>, size_t> seen;
    for (size_t i = 0; i < inputs.size(); ++i) {
      for (const auto& key : inputs[i].finished()) {
        if (!seen.emplace(key, i).second) {
          throw Error(o.inputs[i], 0, 0, "",
                      "run " + std::to_string(key.second) + " at point " +
                          std::to_string(key.first) + " is also in '" + o.inputs[seen[key]] + "'");
        }
      }
    }
    info.shard = 0;
    info.shards = 1;
    // Written beside the output and renamed into place when complete: no half-merged file.
    const std::string staging = o.results + ".merging";
    std::error_code ec;
    if (std::filesystem::exists(o.results, ec)) {
      throw Error("<options>", 0, 0, "-o", "'" + o.results + "' exists; expected a new file");
    }
    std::filesystem::remove(staging, ec);
    std::filesystem::remove(staging + "-wal", ec);
    std::filesystem::remove(staging + "-shm", ec);
    {
      batch::ResultsStore out = batch::ResultsStore::create(staging, info);
      for (const batch::ResultsStore& in : inputs) {
        for (const batch::RunRow& r : in.rows()) out.write(r);
      }
    }
    std::filesystem::rename(staging, o.results);
    const long expected = info.grid_points * info.runs_per_point;
    const long have = static_cast<long>(seen.size());
    spdlog::info("batch merge: {} of {} runs from {} files into {}", have, expected, inputs.size(),
                 o.results);
    if (have < expected) spdlog::warn("batch merge: {} runs missing", expected - have);
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
}

std::string rate_text(const nlohmann::ordered_json& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f [%.3f, %.3f]", r["rate"].get<double>(),
                r["wilson95"][0].get<double>(), r["wilson95"][1].get<double>());
  return buf;
}

int batch_compare_command(const BatchOptions& o) {
  const batch::ResultsStore a = batch::ResultsStore::open(o.compare[0]);
  const batch::ResultsStore b = batch::ResultsStore::open(o.compare[1]);
  const nlohmann::ordered_json out = batch::compare(a.rows(), b.rows());
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("A: %s\nB: %s\n", o.compare[0].c_str(), o.compare[1].c_str());
  std::printf("%-6s %6s %22s %22s %7s %7s %10s\n", "point", "pairs", "A success (Wilson 95%)",
              "B success (Wilson 95%)", "A only", "B only", "McNemar p");
  auto line = [](const std::string& label, const nlohmann::ordered_json& j) {
    std::printf("%-6s %6ld %22s %22s %7ld %7ld %10.4g\n", label.c_str(), j["pairs"].get<long>(),
                rate_text(j["a_success_rate"]).c_str(), rate_text(j["b_success_rate"]).c_str(),
                j["only_a_succeeds"].get<long>(), j["only_b_succeeds"].get<long>(),
                j["mcnemar_exact_p"].get<double>());
  };
  for (const auto& j : out["points"]) line(std::to_string(j["point"].get<long>()), j);
  line("all", out["all"]);
  return 0;
}

int batch_report_command(const BatchOptions& o) {
  try {
    if (!o.compare.empty()) {
      if (!o.results.empty()) {
        throw Error("<options>", 0, 0, "--compare",
                    "give either a results file or --compare A B, not both");
      }
      return batch_compare_command(o);
    }
    if (o.results.empty()) {
      throw Error("<options>", 0, 0, "results",
                  "missing; expected a results file (or --compare A B)");
    }
    const batch::ResultsStore store = batch::ResultsStore::open(o.results);
    const std::vector<batch::RunRow> rows = store.rows();
    const nlohmann::ordered_json out = batch::report(rows, o.by, o.bins);
    if (!o.plots.empty()) {
#ifdef SNOOKIE_HAVE_RENDER
      write_batch_plots(out, o.by, rows, store.info(), o.plots);
#else
      throw Error("<options>", 0, 0, "--plots", "this snookie was built without rendering");
#endif
    }
    if (o.json) {
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    std::printf("%-48s %6s %22s %22s %9s\n", o.by.empty() ? "point: grid" : "group", "runs",
                "success (Wilson 95%)", "collision (Wilson 95%)", "false/min");
    // A group as key=value, or key in [from, to) for a bin.
    auto group_text = [](const nlohmann::ordered_json& g) {
      std::string text;
      for (const auto& [key, value] : g.items()) {
        char buf[96];
        if (value.is_object()) {
          std::snprintf(buf, sizeof buf, " in [%.4g, %.4g)", value["from"].get<double>(),
                        value["to"].get<double>());
        } else {
          std::snprintf(buf, sizeof buf, "=%s", value.get<std::string>().c_str());
        }
        text += (text.empty() ? "" : " ") + key + buf;
      }
      return text.empty() ? std::string("-") : text;
    };
    for (const auto& j : out) {
      const std::string label = j.contains("group") ? group_text(j["group"])
                                                    : std::to_string(j["point"].get<long>()) +
                                                          ": " + group_text(j["grid"]);
      std::printf("%-48s %6ld %22s %22s %9.3f\n", label.c_str(), j["runs"].get<long>(),
                  rate_text(j["success_rate"]).c_str(), rate_text(j["collision_rate"]).c_str(),
                  j["false_detections_per_minute"].get<double>());
    }
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
}

// Rebuilds a run's world from the results file (the spec and base world it keeps; the files
// they name, such as meshes, where they were), runs it again through the public API, and
// checks that it gives the row's drawn values and outcome columns; with -o, writes its run
// folder.
int batch_replay_command(const BatchOptions& o) {
  try {
    const batch::ResultsStore store = batch::ResultsStore::open(o.results);
    const batch::BatchInfo info = store.info();
    std::optional<batch::RunRow> stored;
    for (const batch::RunRow& r : store.rows()) {
      if (r.point == o.point && r.run == o.run_index) stored = r;
    }
    if (!stored) {
      throw Error("<options>", 0, 0, "run",
                  "no run " + std::to_string(o.run_index) + " at grid point " +
                      std::to_string(o.point) + " in '" + o.results + "'");
    }
    world::FieldSpec spec =
        world::parse_field_spec(info.spec, o.results + " (spec)", info.spec_dir);
    spec.base_world = info.base_world;  // as the batch read it
    spec.base_name = info.base_name;
    spec.base_dir = info.base_dir;
    spec.runs_per_point = info.runs_per_point;
    const batch::RunValues run = batch::run_values(spec, o.point, o.run_index);
    std::vector<Override> values;
    for (const world::Override& v : run.overrides) values.push_back({v.key, v.value});
    nlohmann::ordered_json drawn = nlohmann::ordered_json::object();
    for (const world::Override& d : run.drawn) drawn[d.key] = d.value;
    if (drawn.dump() != stored->drawn) {
      spdlog::error("replay of point {} run {} draws {} against the row's {}", o.point, o.run_index,
                    drawn.dump(), stored->drawn);
      return 1;
    }
    Simulation s(World::parse(info.base_world, info.base_name, info.base_dir, values));
    if (o.render && o.out_dir.empty()) {
      throw Error("<options>", 0, 0, "--render", "expected -o DIR too: the folder for the video");
    }
#ifndef SNOOKIE_HAVE_RENDER
    if (o.render)
      throw Error("<options>", 0, 0, "--render", "this snookie was built without rendering");
#endif
    const std::filesystem::path out = o.out_dir;
    std::unique_ptr<io::OutputDir> staged;
    if (!out.empty()) {
      staged = stage_output_or_report(out);
      if (!staged) return kUsageError;
    }
    const Outcome& outcome = s.run();
    batch::RunRow again;
    batch::fill_outcome(again, outcome, s.time());
    if (staged) {
      s.write_run_folder(staged->staging().string(), 0);
#ifdef SNOOKIE_HAVE_RENDER
      if (o.render) {
        render_run_folder(
            staged->staging(),
            "point " + std::to_string(o.point) + " run " + std::to_string(o.run_index), false);
      }
#endif
      staged->commit();
    }
    auto same = [](const std::optional<double>& a, const std::optional<double>& b) {
      return a.has_value() == b.has_value() && (!a || *a == *b);
    };
    const bool equal =
        again.outcome == stored->outcome && again.error == stored->error &&
        same(again.contact_time, stored->contact_time) &&
        again.contact_obstacle == stored->contact_obstacle &&
        same(again.detection_time, stored->detection_time) &&
        same(again.angle_error_deg, stored->angle_error_deg) &&
        same(again.min_clearance, stored->min_clearance) &&
        same(again.detection_distance, stored->detection_distance) &&
        same(again.goal_time, stored->goal_time) && same(again.contact_x, stored->contact_x) &&
        same(again.contact_y, stored->contact_y) && same(again.contact_z, stored->contact_z) &&
        again.path_length == stored->path_length && again.simulated_s == stored->simulated_s;
    if (!equal) {
      spdlog::error("replay of point {} run {} differs from its row: {} against {}", o.point,
                    o.run_index, again.outcome, stored->outcome);
      return 1;
    }
    std::printf("point %ld run %ld: %s, as recorded\n", o.point, o.run_index,
                again.outcome.c_str());
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  } catch (const std::exception& e) {  // a failed render: nothing was committed
    spdlog::error("{}", e.what());
    return 1;
  }
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Every row as CSV: the row's columns, then a column per drawn value (the spec's keys).
int batch_export_command(const BatchOptions& o) {
  try {
    const batch::ResultsStore store = batch::ResultsStore::open(o.results);
    const std::vector<batch::RunRow> rows = store.rows();
    std::vector<std::string> keys;
    if (!rows.empty()) {
      const nlohmann::ordered_json first = nlohmann::ordered_json::parse(rows.front().drawn);
      for (const auto& [key, value] : first.items()) keys.push_back(key);
    }
    auto number = [](const std::optional<double>& x) {
      if (!x) return std::string();
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", *x);
      return std::string(buf);
    };
    std::string out =
        "point,run,seed,outcome,error,contact_time_s,contact_obstacle,detection_time_s,"
        "angle_error_deg,detection_distance_m,min_clearance_m,goal_time_s,path_length_m,"
        "simulated_s,wall_s";
    for (const std::string& k : keys) out += "," + csv_field(k);
    out += "\n";
    for (const batch::RunRow& r : rows) {
      out += std::to_string(r.point) + "," + std::to_string(r.run) + "," + r.seed + "," +
             r.outcome + "," + csv_field(r.error) + "," + number(r.contact_time) + "," +
             csv_field(r.contact_obstacle) + "," + number(r.detection_time) + "," +
             number(r.angle_error_deg) + "," + number(r.detection_distance) + "," +
             number(r.min_clearance) + "," + number(r.goal_time) + "," + number(r.path_length) +
             "," + number(r.simulated_s) + "," + number(r.wall_s);
      const nlohmann::ordered_json drawn = nlohmann::ordered_json::parse(r.drawn);
      for (const std::string& k : keys) {
        out += "," + csv_field(drawn.contains(k) ? drawn[k].get<std::string>() : "");
      }
      out += "\n";
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
}

int batch_command(const BatchOptions& o) {
  if (o.export_ && *o.export_) return batch_export_command(o);
  if (o.run && *o.run) return batch_run_command(o);
  if (o.report && *o.report) return batch_report_command(o);
  if (o.replay && *o.replay) return batch_replay_command(o);
  if (o.merge && *o.merge) return batch_merge_command(o);
  return kUsageError;
}

}  // namespace snookie::cli
