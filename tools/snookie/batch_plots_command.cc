// `snookie batch report --plots DIR`: the report's success rate against its first numeric key
// (a --by key, or a grid axis), and the failed runs' first contacts seen from above.
#include "batch_plots_command.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

#include "render/batch_plots.h"
#include "snookie/error.h"
#include "world/field_spec.h"

namespace snookie::cli {
namespace {

std::optional<double> number_of(const nlohmann::ordered_json& v) {
  if (v.is_object()) return 0.5 * (v["from"].get<double>() + v["to"].get<double>());  // a bin
  const std::string text = v.get<std::string>();
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') return std::nullopt;
  return x;
}

}  // namespace

void write_batch_plots(const nlohmann::ordered_json& report, const std::vector<std::string>& by,
                       const std::vector<batch::RunRow>& rows, const batch::BatchInfo& info,
                       const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("<options>", 0, 0, "--plots", "cannot create '" + dir + "': " + ec.message());
  const char* groups_key = by.empty() ? "grid" : "group";
  // The x axis: the first key whose every value is a number.
  std::string x_key;
  if (!report.empty()) {
    for (const auto& [key, value] : report.front()[groups_key].items()) {
      bool numeric = true;
      for (const auto& j : report) numeric = numeric && number_of(j[groups_key][key]).has_value();
      if (numeric) {
        x_key = key;
        break;
      }
    }
  }
  if (x_key.empty()) {
    spdlog::info("batch report: no numeric {} value to plot the rate against", groups_key);
  } else {
    std::map<std::string, render::RateSeries> series;
    for (const auto& j : report) {
      std::string label;
      for (const auto& [key, value] : j[groups_key].items()) {
        if (key == x_key) continue;
        label += (label.empty() ? "" : ", ") + key + "=" +
                 (value.is_string() ? value.get<std::string>() : value.dump());
      }
      render::RateSeries& s = series[label];
      s.label = label.empty() ? "all runs" : label;
      s.x.push_back(*number_of(j[groups_key][x_key]));
      s.rate.push_back(j["success_rate"]["rate"].get<double>());
      s.low.push_back(j["success_rate"]["wilson95"][0].get<double>());
      s.high.push_back(j["success_rate"]["wilson95"][1].get<double>());
    }
    std::vector<render::RateSeries> lines;
    for (auto& [label, s] : series) {
      std::vector<size_t> order(s.x.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.x[a] < s.x[b]; });
      render::RateSeries sorted{s.label, {}, {}, {}, {}};
      for (size_t i : order) {
        sorted.x.push_back(s.x[i]);
        sorted.rate.push_back(s.rate[i]);
        sorted.low.push_back(s.low[i]);
        sorted.high.push_back(s.high[i]);
      }
      lines.push_back(std::move(sorted));
    }
    render::write_png(render::rate_plot("success rate (ok or reached) against " + x_key, x_key,
                                        "success rate", lines),
                      fs::path(dir) / "success_rate.png");
  }
  std::vector<render::MapPoint> contacts;
  for (const batch::RunRow& r : rows) {
    if (r.outcome == "collision" && r.contact_x && r.contact_y) {
      contacts.push_back({*r.contact_x, *r.contact_y});
    }
  }
  std::optional<render::MapPoint> start;
  try {  // the spec the batch keeps, for its start; without its files, no start marker
    const world::FieldSpec spec = world::parse_field_spec(info.spec, "spec", info.spec_dir);
    start = render::MapPoint{spec.start_position[0], spec.start_position[1]};
  } catch (const Error&) {
  }
  render::write_png(
      render::failure_map(std::to_string(contacts.size()) + " of " + std::to_string(rows.size()) +
                              " runs collided: first contacts, seen from above",
                          contacts, start),
      fs::path(dir) / "failures.png");
}

}  // namespace snookie::cli
