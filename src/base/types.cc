#include "snookie/types.h"

namespace snookie {

const char* integrator_name(SensorIntegrator i) {
  return i == SensorIntegrator::kPaper ? "paper" : "fast";
}

std::optional<SensorIntegrator> integrator_from_name(std::string_view name) {
  if (name == "fast") return SensorIntegrator::kFast;
  if (name == "paper") return SensorIntegrator::kPaper;
  return std::nullopt;
}

}  // namespace snookie
