// Thruster commands that Python writes (through a NumPy view) and a simulation reads at each
// controller tick: a controller with no Python in its loop.
#pragma once

#include <cstddef>
#include <vector>

#include "snookie/controller.h"

namespace snookie::python {

class HeldCommands : public Controller {
 public:
  explicit HeldCommands(size_t n) : commands_(n, 0.0) {}
  std::vector<double> update(const ControllerInput&) override { return commands_; }
  std::vector<double>& commands() { return commands_; }

 private:
  std::vector<double> commands_;
};

}  // namespace snookie::python
