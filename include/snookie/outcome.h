// How a run ended: collision outcome, clearance and the wall-avoidance events (paper §VI).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "snookie/types.h"

namespace snookie {

enum class Result {
  kOk,         // no contact (so far)
  kCollision,  // the hull touched an obstacle
  kDiverged,   // the state became non-finite or left the world's limits; the run stopped
  kReached,    // the world's goal reached without contact; the run stopped there
  kTimeout,    // the world's goal not reached by the end of the run, without contact
};
const char* result_name(Result r);  // "ok", "collision", "diverged", "reached", "timeout"

// Phase of the wall-avoidance manoeuvre (§VI): cruise, full reverse after a detection, turn
// towards the mirrored velocity, then cruise again.
enum class Phase { kCruise, kReverse, kTurn };
const char* phase_name(Phase p);  // "cruise", "reverse", "turn"

struct Contact {
  std::string obstacle;     // the obstacle's name
  int obstacle_index = -1;  // its place in the world's list of obstacles
  double time = 0;          // [s]
  Vec3 point{};             // contact point on the obstacle, world frame [m]
  double depth = 0;         // penetration [m], >= 0
};

// A transition of the avoidance state machine. The first kReverse is the wall detection.
struct AvoidanceEvent {
  double time = 0;               // [s]
  Phase phase = Phase::kCruise;  // the phase entered
  Vec3 position{};               // centre of gravity, world frame [m]
  // At a detection: the population vector (unit, world axes), the true direction to the nearest
  // obstacle (zero when none is in range), the angle between them [rad], and the bearing of
  // the mirrored velocity the vehicle turns to [rad].
  Vec3 estimated_direction{}, true_direction{};
  double angle_error = 0;
  double desired_bearing = 0;
  // At a detection: the distance from the nose's centre to the nearest obstacle surface in
  // range [m]; infinity when none is in range.
  double obstacle_distance = std::numeric_limits<double>::infinity();
};

struct Outcome {
  Result result = Result::kOk;
  std::optional<Contact> first_contact;
  long contact_steps = 0;  // physics steps with at least one hull contact
  // Smallest hull-to-obstacle distance seen at the controller's ticks, and at contacts between
  // them [m]; infinity when the world has no obstacle.
  double min_clearance = std::numeric_limits<double>::infinity();
  std::vector<AvoidanceEvent> events;
  // Where the full reverse after the first detection brought the vehicle to rest (centre of
  // gravity), and the path length of the centre of gravity from the start to the detection and
  // from the detection to that stop [m].
  std::optional<Vec3> stop_point;
  double path_to_detection = 0, path_detection_to_stop = 0;
  std::string diverged_reason;      // with Result::kDiverged
  double time = 0;                  // simulated [s]
  double distance_travelled = 0;    // path length of the centre of gravity [m]
  double max_speed = 0;             // [m/s]
  std::optional<double> goal_time;  // when the goal was reached (with or without contact) [s]
};

}  // namespace snookie
