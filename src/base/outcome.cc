#include "snookie/outcome.h"

namespace snookie {

const char* result_name(Result r) {
  switch (r) {
    case Result::kOk:
      return "ok";
    case Result::kCollision:
      return "collision";
    case Result::kDiverged:
      return "diverged";
    case Result::kReached:
      return "reached";
    case Result::kTimeout:
      return "timeout";
  }
  return "?";
}

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::kCruise:
      return "cruise";
    case Phase::kReverse:
      return "reverse";
    case Phase::kTurn:
      return "turn";
  }
  return "?";
}

}  // namespace snookie
