// The obstacles a field spec's generators place for one run (docs/batch.md, "Generators"):
// drawn from the run's seed alone, so the same spec gives the same field on any machine, with
// any number of jobs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "world/field_spec.h"
#include "world/overrides.h"

namespace snookie::batch {

// The run's generated obstacles, in the spec's order, each an override that appends it to the
// base world's obstacles ("obstacles[+]" = its YAML). Throws snookie::Error located at the
// generator when one cannot be placed in 1 000 tries (its region too full for its count and
// spacing).
// With `drawn`, the drawn numbers of each generator of one obstacle are appended to it, named
// by the generator's key ("generate[0].incidence_deg").
std::vector<world::Override> generate_obstacles(const world::FieldSpec& spec, std::uint64_t seed,
                                                std::vector<world::Override>* drawn = nullptr);

// A run's world: `overrides` make it from the base world; `drawn` is what its row records (the
// drawn values, then the numbers of each generator of one obstacle).
struct RunValues {
  std::vector<world::Override> overrides, drawn;
};
RunValues run_values(const world::FieldSpec& spec, long point, long run);

// The keys of RunValues::drawn, which every run of the spec has: a column of the results each.
// Throws as generate_obstacles does.
std::vector<std::string> drawn_keys(const world::FieldSpec& spec);

// Every value that makes run `run` at grid point `point`: the drawn values (draw_values),
// then the generated obstacles.
std::vector<world::Override> run_overrides(const world::FieldSpec& spec, long point, long run);

// Places the generators' obstacles for the first run and loads its world, so that a region too
// full for its count, or a field that touches the hull at the start, fails before a batch
// starts. Throws snookie::Error.
void try_generators(const world::FieldSpec& spec);

}  // namespace snookie::batch
