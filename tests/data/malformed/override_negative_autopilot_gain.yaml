# expect: expected a number >= 0, got -2
# key: vehicle.overrides.autopilot.depth.kp
# line: 8
vehicle:
  file: ../../../worlds/vehicles/snookie.yaml
  overrides:
    autopilot:
      depth: {kp: -2, kd: 40}
