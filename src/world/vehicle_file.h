// Reading vehicle parameters from a YAML map (used by the world loader).
#pragma once

#include "model/vehicle.h"
#include "world/yaml_reader.h"

namespace snookie::world {

// Reads a vehicle map into p. With require_all, every key must be present (a vehicle file or
// an inline definition); without it the map holds overrides over p.
void read_vehicle(MapReader& map, model::VehicleParams& p, bool require_all);

}  // namespace snookie::world
