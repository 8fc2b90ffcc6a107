# expect: expected paper (the voltages themselves) or compensated
# expect: got 'fish'
# key: mission.avoidance.detector
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  speed: 0.1
  avoidance: {detector: fish}
