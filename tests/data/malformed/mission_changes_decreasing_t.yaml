# expect: expected change times in increasing order
# key: mission.changes[1].t
# line: 9
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  depth: 2
  changes:
    - {t: 10, depth: 2.5}
    - {t: 5, bearing_deg: 90}
