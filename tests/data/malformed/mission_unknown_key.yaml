# expect: unknown key
# expect: bearing_deg
# key: mission.heading_deg
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
mission:
  depth: 2
  heading_deg: 90
