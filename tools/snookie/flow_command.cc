// `snookie flow compare`: the nose's flow models side by side near a wall (snookie/flow.h):
// the sensors' v_s under the mirror model and the exact flow, the wall's change of it under
// each, and the nose sphere's added mass near the wall.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "command_support.h"
#include "commands.h"
#include "io/run_files.h"
#include "snookie/error.h"
#include "snookie/flow.h"
#ifdef SNOOKIE_HAVE_RENDER
#include "render/line_plot.h"
#endif

namespace snookie::cli {
namespace {

// The wall's change of v_s under two models (each with and without the wall), its Euclidean norm
// over the sensors, and the ratio of the norms: mirror over exact (how much of the exact wall
// signal the mirror model gives), or the hull over the nose sphere alone by the same panels
// (what the body behind the nose changes; the discretisation error cancels in part).
struct Change {
  std::vector<double> a, b;  // per sensor [m/s]
  double a_norm = 0, b_norm = 0, ratio = 0;
};
Change change(const std::vector<double>& a, const std::vector<double>& a_free,
              const std::vector<double>& b, const std::vector<double>& b_free) {
  Change c;
  for (size_t i = 0; i < a.size(); ++i) {
    c.a.push_back(a[i] - a_free[i]);
    c.b.push_back(b[i] - b_free[i]);
    c.a_norm += c.a.back() * c.a.back();
    c.b_norm += c.b.back() * c.b.back();
  }
  c.a_norm = std::sqrt(c.a_norm);
  c.b_norm = std::sqrt(c.b_norm);
  c.ratio = c.b_norm > 0 ? c.a_norm / c.b_norm : std::nan("");
  return c;
}
Change mirror_change(const FlowComparisonPoint& p) {
  return change(p.mirror, p.free, p.exact, p.free);
}
Change hull_change(const FlowComparisonPoint& p) {
  return change(p.hull, p.hull_free, p.panel_sphere, p.panel_sphere_free);
}

nlohmann::json to_json(const FlowComparison& c) {
  nlohmann::json j;
  j["radius_m"] = c.radius;
  j["speed_m_s"] = c.speed;
  j["sensors"] = c.sensors;
  j["gap"] = "nose sphere's surface to the wall [m]";
  j["incidence"] = "angle between the velocity and the wall's normal, 0 head-on [deg]";
  j["baseline"] = "free: the same nose and motion with no obstacle (the free stream)";
  j["exact"] = "a direct solve of the sphere-wall problem at each gap (not the run's table)";
  j["hull"] =
      "with --hull: the panel method (about 2 cm panels) on the capsule and on the nose sphere "
      "alone, each sensor reading its nearest panel; gaps from 1 cm";
  for (const FlowComparisonPoint& p : c.points) {
    const Change d = mirror_change(p);
    j["points"].push_back({{"gap_m", p.gap},
                           {"incidence_deg", p.incidence_deg},
                           {"free_m_s", p.free},
                           {"mirror_m_s", p.mirror},
                           {"exact_m_s", p.exact},
                           {"mirror_change_m_s", d.a},
                           {"exact_change_m_s", d.b},
                           {"mirror_change_norm_m_s", d.a_norm},
                           {"exact_change_norm_m_s", d.b_norm},
                           {"mirror_over_exact", d.ratio}});
    if (!p.hull.empty()) {
      nlohmann::json& q = j["points"].back();
      q["hull_m_s"] = p.hull;
      q["hull_free_m_s"] = p.hull_free;
      q["panel_sphere_m_s"] = p.panel_sphere;
      q["panel_sphere_free_m_s"] = p.panel_sphere_free;
      const Change hc = hull_change(p);
      q["hull_change_norm_m_s"] = hc.a_norm;
      q["panel_sphere_change_norm_m_s"] = hc.b_norm;
      q["hull_over_sphere"] = hc.ratio;
    }
  }
  for (const AddedMassPoint& a : c.added_mass)
    j["added_mass"].push_back({{"h_over_a", a.h},
                               {"mirror_normal", a.mirror_normal},
                               {"exact_normal", a.exact_normal},
                               {"series_normal", a.series_normal},
                               {"mirror_parallel", a.mirror_parallel},
                               {"exact_parallel", a.exact_parallel},
                               {"series_parallel", a.series_parallel}});
  return j;
}

void print_table(const FlowComparison& c, const FlowComparisonOptions& o) {
  std::cout << fmt::format(
      "Wall signal of the mirror model over the exact flow's, |dv_s| over the {} sensors\n"
      "(nose radius {} m, {} m/s; gap: nose surface to wall):\n",
      c.sensors.size(), c.radius, c.speed);
  std::cout << fmt::format("{:>10}", "gap [m]");
  for (double a : o.incidences_deg) std::cout << fmt::format("{:>9}", fmt::format("{:g} deg", a));
  std::cout << fmt::format("   exact |dv_s| at 0 deg [mm/s]\n");
  size_t k = 0;
  for (double g : o.gaps) {
    std::cout << fmt::format("{:>10g}", g);
    double head_on = 0;
    for (size_t i = 0; i < o.incidences_deg.size(); ++i, ++k) {
      const Change d = mirror_change(c.points[k]);
      if (i == 0) head_on = d.b_norm;
      std::cout << fmt::format("{:>9.3f}", d.ratio);
    }
    std::cout << fmt::format("   {:.4g}\n", head_on * 1e3);
  }
  if (o.hull) {
    std::cout << "\nThe hull's wall signal over the nose sphere's alone (panel method, the same "
                 "nose panels):\n";
    std::cout << fmt::format("{:>10}", "gap [m]");
    for (double a : o.incidences_deg) std::cout << fmt::format("{:>9}", fmt::format("{:g} deg", a));
    std::cout << "\n";
    size_t q = 0;
    for (double g : o.gaps) {
      if (c.points[q].hull.empty()) {
        q += o.incidences_deg.size();
        continue;
      }
      std::cout << fmt::format("{:>10g}", g);
      for (size_t i = 0; i < o.incidences_deg.size(); ++i, ++q)
        std::cout << fmt::format("{:>9.3f}", hull_change(c.points[q]).ratio);
      std::cout << "\n";
    }
    const FlowComparisonPoint& p0 = c.points.back();
    if (!p0.hull_free.empty())
      std::cout << fmt::format(
          "Free stream at the first sensor: hull {:.4f} m/s, nose sphere (panels) {:.4f} m/s, "
          "(3/2) V sin 45 = {:.4f} m/s\n",
          p0.hull_free[0], p0.panel_sphere_free[0], 1.5 * c.speed * std::sin(M_PI / 4));
  }
  std::cout << "\nAdded-mass coefficient of the nose sphere (h: centre to wall over radius):\n";
  std::cout << fmt::format("{:>6} {:>9} {:>9} {:>9}   {:>9} {:>9} {:>9}\n", "h", "mirror n",
                           "exact n", "series n", "mirror p", "exact p", "series p");
  for (const AddedMassPoint& a : c.added_mass)
    std::cout << fmt::format("{:>6g} {:>9.5f} {:>9.5f} {:>9.5f}   {:>9.5f} {:>9.5f} {:>9.5f}\n",
                             a.h, a.mirror_normal, a.exact_normal, a.series_normal,
                             a.mirror_parallel, a.exact_parallel, a.series_parallel);
}

#ifdef SNOOKIE_HAVE_RENDER
void write_plots(const FlowComparison& c, const FlowComparisonOptions& o,
                 const std::filesystem::path& dir) {
  std::vector<render::LineSeries> ratio, signal;
  size_t n = o.incidences_deg.size();
  for (size_t i = 0; i < n; ++i) {
    render::LineSeries r{fmt::format("{:g} deg", o.incidences_deg[i]), {}, {}};
    render::LineSeries e{fmt::format("exact, {:g} deg", o.incidences_deg[i]), {}, {}};
    render::LineSeries m{fmt::format("mirror, {:g} deg", o.incidences_deg[i]), {}, {}, true};
    for (size_t g = 0; g < o.gaps.size(); ++g) {
      const Change d = mirror_change(c.points[g * n + i]);
      const double x = std::log10(o.gaps[g]);
      r.x.push_back(x);
      r.y.push_back(d.ratio);
      e.x.push_back(x);
      e.y.push_back(std::log10(d.b_norm * 1e3));
      m.x.push_back(x);
      m.y.push_back(std::log10(d.a_norm * 1e3));
    }
    ratio.push_back(r);
    if (i == 0 || i + 1 == n || 2 * i + 1 == n) {  // head-on, grazing and the middle
      signal.push_back(e);
      signal.push_back(m);
    }
  }
  render::write_png(
      render::line_plot("The mirror model's wall signal over the exact flow's", "log10 (gap / 1 m)",
                        "|dv_s| mirror / |dv_s| exact", ratio, 1.0),
      dir / "flow_change_ratio.png");
  render::write_png(render::line_plot("The wall's change of the sensors' v_s (norm over the array)",
                                      "log10 (gap / 1 m)", "log10 (|dv_s| / 1 mm/s)", signal,
                                      std::numeric_limits<double>::quiet_NaN()),
                    dir / "flow_change.png");
  std::vector<render::LineSeries> am(6);
  am[0].label = "exact, normal";
  am[1].label = "mirror, normal";
  am[2].label = "series, normal";
  am[3].label = "exact, parallel";
  am[4].label = "mirror, parallel";
  am[5].label = "series, parallel";
  am[2].dashed = am[5].dashed = true;
  for (const AddedMassPoint& a : c.added_mass) {
    const double y[6] = {a.exact_normal,   a.mirror_normal,   a.series_normal,
                         a.exact_parallel, a.mirror_parallel, a.series_parallel};
    for (int k = 0; k < 6; ++k) {
      am[k].x.push_back(a.h);
      am[k].y.push_back(y[k]);
    }
  }
  render::write_png(
      render::line_plot("Added mass of the nose sphere near a wall", "h / a", "C_m", am, 0.5),
      dir / "added_mass.png");
}
#endif

}  // namespace

void add_flow_options(CLI::App& app, FlowOptions& o) {
  app.require_subcommand(1);
  CLI::App* compare = app.add_subcommand(
      "compare", "The sensors' v_s and the nose's added mass near a wall, mirror against exact");
  o.world = std::string(SNOOKIE_WORLDS_DIR) + "/fig9_wall45.yaml";
  compare->add_option("--world", o.world, "The world whose vehicle's sensors to use")
      ->capture_default_str();
  compare->add_flag("--json", o.json, "Print JSON instead of tables");
  compare->add_option("--plots", o.plots, "Write PNG plots into this folder");
  compare->add_flag("--hull", o.hull,
                    "Also the whole hull by the panel method, gaps from 1 cm (about 15 s)");
  o.compare = compare;
}

int flow_command(const FlowOptions& o) {
  const std::optional<World> world = load_world_or_report(o.world);
  if (!world) return kUsageError;
  FlowComparisonOptions options;
  options.hull = o.hull;
  FlowComparison c;
  try {
    c = compare_flow_models(*world, options);
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
  if (o.json)
    std::cout << to_json(c).dump(2) << "\n";
  else
    print_table(c, options);
  if (!o.plots.empty()) {
#ifdef SNOOKIE_HAVE_RENDER
    const std::unique_ptr<io::OutputDir> staged = stage_output_or_report(o.plots);
    if (!staged) return kUsageError;
    write_plots(c, options, staged->staging());
    io::write_text(staged->staging() / "summary.json", to_json(c).dump(2) + "\n");
    staged->commit();
    spdlog::info("wrote {}", o.plots);
#else
    spdlog::error("--plots: this build has no renderer");
    return kUsageError;
#endif
  }
  return 0;
}

}  // namespace snookie::cli
