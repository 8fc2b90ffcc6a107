# expect: expected mirror (the paper's mirrored velocity) or along
# expect: got 'round'
# key: mission.avoidance.steering
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  speed: 0.1
  avoidance: {steering: round}
