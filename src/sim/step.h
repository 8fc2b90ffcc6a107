// One physics step, and a whole run.
#pragma once

#include <functional>

#include "model/model.h"
#include "sim/data.h"

namespace snookie::sim {

// Advances d by one physics step of m.sim.dt.
void step(const model::Model& m, Data& d);

// Records the start, then steps until m.sim.duration, a divergence, or (when the model asks
// for it) the first contact. `progress`, when given, is called about once per simulated second.
void run(const model::Model& m, Data& d, const std::function<void(const Data&)>& progress = {});

}  // namespace snookie::sim
