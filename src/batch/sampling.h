// The values of each run of a batch, drawn from a counter-based hash of (spec seed, grid point,
// run index, value): the same spec gives the same worlds on any machine, with any number of
// jobs, in any order of scheduling.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "world/field_spec.h"
#include "world/overrides.h"

namespace snookie::batch {

// SplitMix64's finaliser: a bijection of 64-bit words that mixes every input bit into every
// output bit.
std::uint64_t mix(std::uint64_t x);
// The seed of run `run` at grid point `point`.
std::uint64_t run_seed(std::uint64_t spec_seed, long point, long run);
// A uniform number in [0, 1) (53 bits): draw `counter` of value `stream` of a run.
double unit_draw(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);

// Draws from `d` (kUniform, kNormal within its bounds, or kChoice of numbers) with the counters
// from `counter` on, which it advances past the draws it used.
double draw_number(const world::Distribution& d, std::uint64_t seed, std::uint64_t stream,
                   std::uint64_t& counter);
// One of n (> 0) indices, equally likely; advances `counter` by one.
size_t draw_index(size_t n, std::uint64_t seed, std::uint64_t stream, std::uint64_t& counter);

// The number of grid points: the product of the grid axes' lengths (1 without any).
long grid_points(const world::FieldSpec& spec);
// The values of run `run` at grid point `point`, in the spec's order, as overrides of the base
// world; a grid axis takes its value at this point (the last axis varies fastest).
std::vector<world::Override> draw_values(const world::FieldSpec& spec, long point, long run);

}  // namespace snookie::batch
