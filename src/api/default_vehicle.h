// The vehicle file worlds/vehicles/snookie.yaml, compiled in, so that a World built in code
// needs no file.
#pragma once

namespace snookie::api {

extern const char* const kDefaultVehicleYaml;

}  // namespace snookie::api
