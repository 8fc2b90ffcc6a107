#include "batch/report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "batch/statistics.h"
#include "snookie/error.h"

namespace snookie::batch {
namespace {

using json = nlohmann::ordered_json;

json rate(long k, long n) {
  const Interval ci = wilson_interval(k, n);
  return {{"rate", n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0},
          {"wilson95", {ci.low, ci.high}}};
}

json quantiles(const std::vector<double>& v) {
  return {{"q10", quantile(v, 0.1)}, {"median", quantile(v, 0.5)}, {"q90", quantile(v, 0.9)}};
}

std::optional<double> as_number(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
  return x;
}

struct Group {
  json key;
  long runs = 0;
  std::map<std::string, long> outcomes;
  long success = 0;
  std::vector<double> clearance, detection;
  long false_detections = 0;
  double simulated_s = 0;
};

void add(Group& g, const RunRow& r) {
  ++g.runs;
  ++g.outcomes[r.outcome];
  g.success += succeeded(r) ? 1 : 0;
  if (r.min_clearance) g.clearance.push_back(*r.min_clearance);
  if (r.detection_distance) g.detection.push_back(*r.detection_distance);
  g.false_detections += r.false_detections;
  g.simulated_s += r.simulated_s;
}

json entry(const Group& g) {
  json j = g.key;
  j["runs"] = g.runs;
  j["outcomes"] = g.outcomes;
  const long collision = g.outcomes.count("collision") ? g.outcomes.at("collision") : 0;
  j["success_rate"] = rate(g.success, g.runs);
  j["collision_rate"] = rate(collision, g.runs);
  if (!g.clearance.empty()) j["min_clearance_m"] = quantiles(g.clearance);
  if (!g.detection.empty()) j["detection_distance_m"] = quantiles(g.detection);
  j["false_detections"] = g.false_detections;
  // Per minute of simulated time, over all the group's runs.
  j["false_detections_per_minute"] =
      g.simulated_s > 0 ? 60.0 * static_cast<double>(g.false_detections) / g.simulated_s : 0.0;
  return j;
}

// How one `by` key labels a row: its drawn text, or the bin its number falls in.
struct Axis {
  std::string key;
  bool binned = false;
  double low = 0, high = 0;
  int bins = 1;
  json label(const std::string& value, long& order) const {
    if (!binned) return value;
    const double x = *as_number(value);
    const double width = (high - low) / bins;
    int i = width > 0 ? static_cast<int>(std::floor((x - low) / width)) : 0;
    i = std::clamp(i, 0, bins - 1);
    order = order * bins + i;
    return {{"from", low + i * width}, {"to", i + 1 == bins ? high : low + (i + 1) * width}};
  }
};

}  // namespace

bool succeeded(const RunRow& row) { return row.outcome == "ok" || row.outcome == "reached"; }

json report(const std::vector<RunRow>& rows, const std::vector<std::string>& by, int bins) {
  json out = json::array();
  if (by.empty()) {
    std::map<long, Group> groups;
    for (const RunRow& r : rows) {
      Group& g = groups[r.point];
      if (g.runs == 0) {
        g.key = {{"point", r.point}, {"grid", json::parse(r.grid.empty() ? "{}" : r.grid)}};
      }
      add(g, r);
    }
    for (const auto& [point, g] : groups) out.push_back(entry(g));
    return out;
  }
  std::vector<json> drawn;
  for (const RunRow& r : rows) drawn.push_back(json::parse(r.drawn.empty() ? "{}" : r.drawn));
  std::vector<Axis> axes;
  for (const std::string& key : by) {
    Axis a;
    a.key = key;
    std::set<std::string> values;
    bool numbers = true;
    double low = INFINITY, high = -INFINITY;
    for (const json& d : drawn) {
      if (!d.contains(key)) {
        std::string known;
        for (const auto& item : d.items()) known += (known.empty() ? "" : ", ") + item.key();
        throw Error("<options>", 0, 0, "--by",
                    "no run drew '" + key + "'; expected one of the drawn keys (" +
                        (known.empty() ? std::string("none") : known) + ")");
      }
      const std::string v = d[key].get<std::string>();
      values.insert(v);
      const std::optional<double> x = as_number(v);
      numbers = numbers && x.has_value();
      if (x) low = std::min(low, *x), high = std::max(high, *x);
    }
    if (numbers && static_cast<int>(values.size()) > bins) {
      a.binned = true;
      a.low = low;
      a.high = high;
      a.bins = bins;
    }
    axes.push_back(a);
  }
  // Groups in order: by bin index for binned keys, by text otherwise.
  std::map<std::pair<long, std::string>, Group> groups;
  for (size_t i = 0; i < rows.size(); ++i) {
    json key = json::object();
    long order = 0;
    for (const Axis& a : axes) key[a.key] = a.label(drawn[i][a.key].get<std::string>(), order);
    Group& g = groups[{order, key.dump()}];
    if (g.runs == 0) g.key = {{"group", key}};
    add(g, rows[i]);
  }
  for (const auto& [k, g] : groups) out.push_back(entry(g));
  return out;
}

json compare(const std::vector<RunRow>& a, const std::vector<RunRow>& b) {
  std::map<std::pair<long, long>, const RunRow*> theirs;
  for (const RunRow& r : b) theirs[{r.point, r.run}] = &r;
  struct Counts {
    long both = 0, a_only = 0, b_only = 0, neither = 0;
  };
  Counts all;
  std::map<long, Counts> points;
  for (const RunRow& r : a) {
    const auto it = theirs.find({r.point, r.run});
    if (it == theirs.end()) continue;
    if (it->second->seed != r.seed) {
      throw Error("<options>", 0, 0, "--compare",
                  "run " + std::to_string(r.run) + " at point " + std::to_string(r.point) +
                      " has seed " + r.seed + " in one file and " + it->second->seed +
                      " in the other; expected two batches on the same seeds (the same spec "
                      "seed and grid)");
    }
    const bool sa = succeeded(r), sb = succeeded(*it->second);
    for (Counts* c : {&all, &points[r.point]}) {
      c->both += sa && sb;
      c->a_only += sa && !sb;
      c->b_only += !sa && sb;
      c->neither += !sa && !sb;
    }
  }
  auto describe = [](const Counts& c) {
    const long n = c.both + c.a_only + c.b_only + c.neither;
    return json{{"pairs", n},
                {"a_success_rate", rate(c.both + c.a_only, n)},
                {"b_success_rate", rate(c.both + c.b_only, n)},
                {"both_succeed", c.both},
                {"only_a_succeeds", c.a_only},
                {"only_b_succeeds", c.b_only},
                {"neither", c.neither},
                {"mcnemar_exact_p", mcnemar_exact(c.a_only, c.b_only)}};
  };
  const json overall = describe(all);
  if (overall["pairs"].get<long>() == 0) {
    throw Error("<options>", 0, 0, "--compare",
                "no run is in both files; expected two batches of the same grid points and runs");
  }
  json per_point = json::array();
  for (const auto& [p, c] : points) {
    json j = describe(c);
    j["point"] = p;
    per_point.push_back(j);
  }
  return {{"all", overall}, {"points", per_point}};
}

}  // namespace snookie::batch
