# expect: expected a positive number, got -50
# key: mission.control_rate_hz
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  depth: 2
  control_rate_hz: -50
