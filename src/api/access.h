// Inside the library only: the Model and Data behind the public World and Simulation, for the
// `snookie` tool and the tests. Not installed.
#pragma once

#include "model/model.h"
#include "sim/data.h"
#include "snookie/simulation.h"
#include "snookie/world.h"

namespace snookie {

struct Access {
  static model::Model& model(World& w);
  static const model::Model& model(const World& w);
  static const model::Model& model(const Simulation& s);
  static const sim::Data& data(const Simulation& s);
};

}  // namespace snookie
