#include "batch/sampling.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snookie::batch {
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t run_seed(std::uint64_t spec_seed, long point, long run) {
  return mix(mix(mix(spec_seed) ^ static_cast<std::uint64_t>(point)) ^
             static_cast<std::uint64_t>(run));
}

double unit_draw(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const std::uint64_t h = mix(mix(seed ^ mix(stream)) ^ counter);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

size_t draw_index(size_t n, std::uint64_t seed, std::uint64_t stream, std::uint64_t& counter) {
  const auto k =
      static_cast<size_t>(std::floor(unit_draw(seed, stream, counter++) * static_cast<double>(n)));
  return std::min(k, n - 1);
}

double draw_number(const world::Distribution& d, std::uint64_t seed, std::uint64_t stream,
                   std::uint64_t& counter) {
  using Kind = world::Distribution::Kind;
  if (d.kind == Kind::kUniform)
    return d.low + (d.high - d.low) * unit_draw(seed, stream, counter++);
  if (d.kind == Kind::kChoice) {
    return std::strtod(d.values[draw_index(d.values.size(), seed, stream, counter)].c_str(),
                       nullptr);
  }
  if (d.kind != Kind::kNormal)
    throw std::logic_error("draw_number: not a uniform, normal or choice");
  // Box-Muller pairs until one falls within [low, high]; the loader refuses ranges that hold
  // less than 1 % of the normal's mass, so 10 000 pairs fail with odds below 1e-40.
  for (int pair = 0; pair < 10000; ++pair) {
    const double u1 = 1.0 - unit_draw(seed, stream, counter++);  // (0, 1]
    const double u2 = unit_draw(seed, stream, counter++);
    const double x = d.mean + d.stddev * std::sqrt(-2 * std::log(u1)) *
                                  std::cos(2 * 3.14159265358979323846 * u2);
    if (x >= d.low && x <= d.high) return x;
  }
  throw std::runtime_error("no normal draw within its bounds in 10000 tries");
}

long grid_points(const world::FieldSpec& spec) {
  long n = 1;
  for (const world::VariedValue& v : spec.vary) {
    if (v.distribution.kind == world::Distribution::Kind::kGrid) {
      n *= static_cast<long>(v.distribution.values.size());
    }
  }
  return n;
}

std::vector<world::Override> draw_values(const world::FieldSpec& spec, long point, long run) {
  using Kind = world::Distribution::Kind;
  const std::uint64_t seed = run_seed(spec.seed, point, run);
  std::vector<world::Override> out(spec.vary.size());
  // Grid axes: the point's digits in mixed radix, the last axis the fastest.
  long rest = point;
  for (size_t i = spec.vary.size(); i-- > 0;) {
    const world::Distribution& d = spec.vary[i].distribution;
    if (d.kind != Kind::kGrid) continue;
    const long n = static_cast<long>(d.values.size());
    out[i] = {spec.vary[i].key, d.values[static_cast<size_t>(rest % n)]};
    rest /= n;
  }
  for (size_t i = 0; i < spec.vary.size(); ++i) {
    const world::Distribution& d = spec.vary[i].distribution;
    const std::uint64_t stream = i;
    std::string value;
    switch (d.kind) {
      case Kind::kGrid:
        continue;
      case Kind::kUniform:
      case Kind::kNormal: {
        std::uint64_t counter = 0;
        value = world::yaml_number(draw_number(d, seed, stream, counter));
        break;
      }
      case Kind::kLatinHypercube: {
        // The run's slice is its rank among the point's runs under a hash of the point and the
        // value alone: a permutation of the slices that no run's order of scheduling touches.
        const std::uint64_t shuffle = mix(mix(spec.seed ^ mix(static_cast<std::uint64_t>(point))) ^
                                          mix(0x4c48530000000000ULL + stream));
        auto key = [&](long j) { return mix(shuffle ^ static_cast<std::uint64_t>(j)); };
        const std::uint64_t mine = key(run);
        long rank = 0;
        for (long j = 0; j < spec.runs_per_point; ++j) {
          const std::uint64_t other = key(j);
          rank += other < mine || (other == mine && j < run);
        }
        const double slice = (static_cast<double>(rank) + unit_draw(seed, stream, 0)) /
                             static_cast<double>(spec.runs_per_point);
        value = world::yaml_number(d.low + (d.high - d.low) * slice);
        break;
      }
      case Kind::kChoice: {
        std::uint64_t counter = 0;
        value = d.values[draw_index(d.values.size(), seed, stream, counter)];
        break;
      }
    }
    out[i] = {spec.vary[i].key, value};
  }
  return out;
}

}  // namespace snookie::batch
