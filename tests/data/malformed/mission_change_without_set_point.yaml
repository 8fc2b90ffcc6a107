# expect: expected at least one of speed, depth, bearing_deg, pitch_deg with t
# key: mission.changes[0].t
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  depth: 2
  changes:
    - {t: 3}
