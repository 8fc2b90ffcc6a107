// One finished run of a batch, as the results store keeps it.
#pragma once

#include <optional>
#include <string>

namespace snookie::batch {

struct RunRow {
  long point = 0, run = 0;
  std::string seed;                    // the run's seed, 16 hex digits
  std::string drawn;                   // the drawn values: a JSON object, key -> YAML text
  std::string grid;                    // the grid values among them (the point's), likewise
  std::string outcome;                 // ok, reached, timeout, collision, diverged or error
  std::string error;                   // the message, with outcome error
  std::optional<double> contact_time;  // first contact [s]
  std::string contact_obstacle;        // its obstacle
  std::optional<double> contact_x, contact_y, contact_z;  // its point, world frame [m]
  std::optional<double> detection_time;                   // the first wall detection [s]
  std::optional<double> angle_error_deg;                  // of its direction estimate [deg]
  std::optional<double> min_clearance;       // hull to obstacles [m]; none without obstacles
  double path_length = 0;                    // of the centre of gravity [m]
  double simulated_s = 0;                    // simulated time [s]
  double wall_s = 0;                         // wall-clock time of the run [s]
  std::optional<double> detection_distance;  // nose centre to the nearest surface then [m]
  std::optional<double> goal_time;           // when the goal was reached [s]
  long detections = 0;                       // wall detections (reverse manoeuvres) in the run
  long false_detections = 0;                 // of them, with no obstacle in the sensors' range
};

}  // namespace snookie::batch
