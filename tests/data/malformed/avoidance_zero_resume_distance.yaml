# expect: expected a positive number, got 0
# key: mission.avoidance.resume_distance
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  speed: 0.1
  avoidance: {rearm: settled, resume_distance: 0}
