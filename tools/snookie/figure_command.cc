// `snookie figure fig7|fig8|fig9`: the paper's drag-rig figures (Figs. 6-8) and the avoidance run
// (Fig. 9).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "command_support.h"
#include "commands.h"
#include "io/output_dir.h"
#include "io/run_files.h"
#include "snookie/error.h"
#include "snookie/sensor.h"
#include "snookie/simulation.h"
#ifdef SNOOKIE_HAVE_RENDER
#include "render/dashboard.h"
#include "render/run_record.h"
#endif

namespace snookie::cli {
namespace {

SensorIntegrator integrator(const FigureOptions& o) {
  return o.paper_integrator ? SensorIntegrator::kPaper : SensorIntegrator::kFast;
}

// A sensor on the sphere's equator (polar 90° from the direction of motion), its preferred
// direction along the meridian, backwards. Azimuth 0 faces the cylinder (+y).
RigSensor equator_sensor(const std::string& name, double azimuth_deg, const Thermistor& p) {
  return RigSensor{name, M_PI / 2, azimuth_deg * M_PI / 180, p};
}

nlohmann::json summary_json(const TraceSummary& s) {
  return {
      {"baseline_v", s.baseline}, {"peak_change_v", s.peak_change}, {"peak_time_s", s.peak_time}};
}

// CSV of columns that share the time axis.
std::string csv(const std::vector<double>& t, const std::vector<std::string>& names,
                const std::vector<const std::vector<double>*>& columns) {
  std::string s = "t_s";
  for (const std::string& n : names) s += "," + n;
  s += "\n";
  auto out = std::back_inserter(s);
  for (size_t k = 0; k < t.size(); ++k) {
    fmt::format_to(out, "{:.4f}", t[k]);
    for (const auto* c : columns) fmt::format_to(out, ",{:.10g}", (*c)[k]);
    s += "\n";
  }
  return s;
}

// The flow models a drag-rig figure shows: the paper's, and beside it the one --flow names.
std::vector<std::string> flow_models(const FigureOptions& o) {
  if (o.flow == "mirror") return {"mirror"};
  return {"mirror", o.flow};
}

// What the drag-rig figures' peak changes are measured from.
constexpr const char* kBaseline =
    "the first sample (t = -5 s, the sphere 0.5 m before its closest approach); free_stream_v "
    "is the thermistor's steady state at the free sphere's slip, without the cylinder";

int fig7(const FigureOptions& o, const std::filesystem::path& dir) {
  // Fig. 6/7: sphere 15 cm, 10 cm/s, cylinder 9 cm, sensor-cylinder gap 1.5 cm,
  // R0 = 1790 Ω, I = 18 mA.
  DragRig rig;
  rig.sphere_radius = 0.075;
  rig.cylinder_radius = 0.045;
  rig.speed = 0.1;
  rig.cylinder_offset =
      cylinder_offset_for_sensor_gap(rig.sphere_radius, rig.cylinder_radius, 0.015);
  rig.integrator = integrator(o);
  Thermistor p;
  p.R0 = 1790;
  p.current = 0.018;
  rig.sensors = {equator_sensor("sensor", 0, p)};
  // The free sphere's slip at the equator is 3/2 of its speed.
  const double free_stream = thermistor_steady_state(p, 1.5 * rig.speed).voltage;
  std::vector<DragRigTrace> traces;
  std::vector<std::string> names;
  std::vector<const std::vector<double>*> cols;
  nlohmann::json models = nlohmann::json::object();
  const std::vector<std::string> shown = flow_models(o);
  for (const std::string& model : shown) {
    rig.flow_model = model;
    traces.push_back(run_drag_rig(rig));
    const TraceSummary s = summarize(traces.back().time, traces.back().voltage[0]);
    models[model] = summary_json(s);
    spdlog::info("fig7 ({}): baseline {:.4f} V, peak change {:+.3f} mV at t = {:+.3f} s", model,
                 s.baseline, 1e3 * s.peak_change, s.peak_time);
  }
  for (size_t k = 0; k < traces.size(); ++k) {
    const std::string suffix = traces.size() > 1 ? "_" + shown[k] : "";
    names.push_back("U" + suffix + "_V");
    names.push_back("vs" + suffix + "_m_s");
    cols.push_back(&traces[k].voltage[0]);
    cols.push_back(&traces[k].speed[0]);
  }
  io::write_text(dir / "fig7.csv", csv(traces[0].time, names, cols));
  nlohmann::json j = {{"figure", "fig7"},
                      {"setup",
                       {{"sphere_diameter_m", 0.15},
                        {"speed_m_s", 0.1},
                        {"cylinder_diameter_m", 0.09},
                        {"sensor_gap_m", 0.015},
                        {"R0_ohm", 1790},
                        {"current_a", 0.018},
                        {"integrator", integrator_name(integrator(o))}}},
                      {"baseline", kBaseline},
                      {"free_stream_v", free_stream},
                      {"sensor", models["mirror"]},
                      {"flow_models", models}};
  io::write_text(dir / "fig7.json", j.dump(2) + "\n");
#ifdef SNOOKIE_HAVE_RENDER
  std::vector<render::Trace> plotted;
  for (size_t k = 0; k < traces.size(); ++k)
    plotted.push_back({"sensor facing the cylinder, " + shown[k] + " flow", &traces[k].voltage[0],
                       render::series_color(k)});
  render::write_png(
      render::trace_plot("Fig. 7: sphere (15 cm) dragged past a cylinder (9 cm), sensor gap 1.5 cm",
                         "U [V]", traces[0].time, plotted, "closest approach"),
      dir / "fig7.png");
#endif
  return 0;
}

int fig8(const FigureOptions& o, const std::filesystem::path& dir) {
  // Fig. 8: Snookie's nose (a sphere of 12.5 cm radius) passing the same cylinder; left and
  // right sensors; minimal sensor-surface gaps 1, 2, 4, 8 cm; Snookie's thermistors.
  const Thermistor p;
  const double free_stream = thermistor_steady_state(p, 1.5 * 0.1).voltage;
  std::vector<std::string> names, labels;
  std::vector<DragRigTrace> traces;
  nlohmann::json models = nlohmann::json::object();
  const std::vector<std::string> shown = flow_models(o);
  for (const std::string& model : shown) {
    nlohmann::json per_gap = nlohmann::json::object();
    for (int cm : {1, 2, 4, 8}) {
      DragRig rig;
      rig.sphere_radius = 0.125;
      rig.cylinder_radius = 0.045;
      rig.cylinder_offset =
          cylinder_offset_for_sensor_gap(rig.sphere_radius, rig.cylinder_radius, cm * 0.01);
      rig.integrator = integrator(o);
      rig.flow_model = model;
      rig.sensors = {equator_sensor("left", 0, p), equator_sensor("right", 180, p)};
      traces.push_back(run_drag_rig(rig));
      const TraceSummary l = summarize(traces.back().time, traces.back().voltage[0]);
      const TraceSummary r = summarize(traces.back().time, traces.back().voltage[1]);
      per_gap[fmt::format("{}cm", cm)] = {{"left", summary_json(l)}, {"right", summary_json(r)}};
      const std::string suffix = shown.size() > 1 ? "_" + model : "";
      names.push_back(fmt::format("U_left_{}cm{}_V", cm, suffix));
      names.push_back(fmt::format("U_right_{}cm{}_V", cm, suffix));
      const std::string label = shown.size() > 1 ? ", " + model : "";
      labels.push_back(fmt::format("left sensor, gap {} cm{}", cm, label));
      labels.push_back(fmt::format("right sensor, gap {} cm{}", cm, label));
      spdlog::info("fig8 {} cm ({}): left {:+.3f} mV, right {:+.3f} mV (peak change)", cm, model,
                   1e3 * l.peak_change, 1e3 * r.peak_change);
    }
    models[model] = per_gap;
  }
  std::vector<const std::vector<double>*> cols;
  for (const auto& t : traces) {
    cols.push_back(&t.voltage[0]);
    cols.push_back(&t.voltage[1]);
  }
  io::write_text(dir / "fig8.csv", csv(traces[0].time, names, cols));
  nlohmann::json j = {{"figure", "fig8"},
                      {"setup",
                       {{"sphere_radius_m", 0.125},
                        {"speed_m_s", 0.1},
                        {"cylinder_diameter_m", 0.09},
                        {"integrator", integrator_name(integrator(o))}}},
                      {"baseline", kBaseline},
                      {"free_stream_v", free_stream},
                      {"gaps", models["mirror"]},
                      {"flow_models", models}};
  io::write_text(dir / "fig8.json", j.dump(2) + "\n");
#ifdef SNOOKIE_HAVE_RENDER
  std::vector<render::Trace> plotted;
  for (size_t k = 0; k < labels.size(); ++k)
    plotted.push_back({labels[k], cols[k], render::series_color(k)});
  render::write_png(render::trace_plot("Fig. 8: Snookie's nose passing the cylinder", "U [V]",
                                       traces[0].time, plotted, "closest approach"),
                    dir / "fig8.png");
#endif
  return 0;
}

// Fig. 9: the closed-loop avoidance run; the run folder plus the figure's numbers.
int fig9(const FigureOptions& o, const std::filesystem::path& dir) {
  SimulationOptions options;
  options.sensor_integrator = integrator(o);
  std::optional<Simulation> simulation = simulation_or_report(o.world, o.set, options);
  if (!simulation) return kUsageError;
  Simulation& s = *simulation;
  const double wall = run_logged(s, o.world);
  s.write_run_folder(dir.string(), wall);
  const Outcome& out = s.outcome();
  const bool avoided = out.result == Result::kOk && !out.first_contact;
  nlohmann::json j = {{"figure", "fig9"},
                      {"world", o.world},
                      {"avoided", avoided},
                      {"outcome", result_name(out.result)},
                      {"paper_path_to_full_stop_m", 0.34}};
  const double path_to_stop = out.path_to_detection + out.path_detection_to_stop;
  if (out.stop_point) {
    // The paper: "The robot starts at (0,0), detects the wall, comes to a full stop after 0.34 m".
    j["path_from_start_to_full_stop_m"] = path_to_stop;
    j["path_from_detection_to_full_stop_m"] = out.path_detection_to_stop;
    j["stop_point_m"] = *out.stop_point;
  }
  j["min_clearance_m"] = std::isfinite(out.min_clearance) ? nlohmann::json(out.min_clearance)
                                                          : nlohmann::json(nullptr);
  io::write_text(dir / "fig9.json", j.dump(2) + "\n");
#ifdef SNOOKIE_HAVE_RENDER
  render::RunRecord run = render::load_run(dir);
  run.name = std::filesystem::path(o.world).stem().string();
  render::write_png(render::path_plot(run), dir / "fig9.png");
#endif
  spdlog::info("fig9: {}; path to the full stop {} m (the paper: 0.34 m)",
               avoided ? "wall avoided" : "wall NOT avoided",
               out.stop_point ? fmt::format("{:.3f}", path_to_stop) : "-");
  return report_outcome(s, wall, o.out_dir.empty() ? "out/fig9" : o.out_dir);
}

}  // namespace

void add_figure_options(CLI::App& app, FigureOptions& o) {
  app.add_option("figure", o.figure, "Which figure: fig7, fig8 (drag rig) or fig9 (avoidance)")
      ->required()
      ->check(CLI::IsMember({"fig7", "fig8", "fig9"}));
  o.world = std::string(SNOOKIE_WORLDS_DIR) + "/fig9_wall45.yaml";
  app.add_option("--world", o.world, "fig9: the world to run")->capture_default_str();
  app.add_option("-o,--out", o.out_dir, "Folder to write (default: out/<figure>)");
  app.add_flag("--paper-integrator", o.paper_integrator,
               "Integrate the thermistors with the paper's 0.01 ms Euler steps");
  app.add_option("--flow", o.flow,
                 "fig7, fig8: a flow model to show beside the paper's mirror model (exact)")
      ->check(CLI::IsMember({"mirror", "exact"}))
      ->capture_default_str();
  add_overrides_option(app, o.set);
}

int figure_command(const FigureOptions& o) {
  const std::filesystem::path out = o.out_dir.empty() ? std::filesystem::path("out") / o.figure
                                                      : std::filesystem::path(o.out_dir);
  const std::unique_ptr<io::OutputDir> staged = stage_output_or_report(out);
  if (!staged) return kUsageError;
  try {
    io::OutputDir& dir = *staged;
    // OutputDir replaces only folders holding a summary.json; figures write one too.
    int rc = 0;
    if (o.figure == "fig9") {
      rc = fig9(o, dir.staging());  // writes the run's own summary.json
      if (rc == kUsageError) return rc;
    } else {
      rc = o.figure == "fig7" ? fig7(o, dir.staging()) : fig8(o, dir.staging());
      io::write_text(dir.staging() / "summary.json",
                     nlohmann::json{{"figure", o.figure}, {"outcome", "ok"}}.dump(2) + "\n");
    }
    dir.commit();
    spdlog::info("wrote {}", out.string());
    return rc;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace snookie::cli
