// snookie's public API: load or build a world, simulate it, read the outcome.
//
//   snookie::World world = snookie::World::load("worlds/fig9_wall45.yaml");
//   snookie::Simulation sim(world);
//   const snookie::Outcome& outcome = sim.run();
//   assert(outcome.result == snookie::Result::kOk);
//
// Every call that takes input throws snookie::Error. No third-party type appears here.
#pragma once

#include "snookie/controller.h"
#include "snookie/error.h"
#include "snookie/flow.h"
#include "snookie/outcome.h"
#include "snookie/sensor.h"
#include "snookie/simulation.h"
#include "snookie/types.h"
#include "snookie/version.h"
#include "snookie/world.h"
