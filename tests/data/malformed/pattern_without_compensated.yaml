# expect: pattern needs `detector: compensated`
# key: mission.avoidance.estimator
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  speed: 0.1
  avoidance:
    estimator: pattern
