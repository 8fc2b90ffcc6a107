# expect: unknown key
# expect: heading_deg
# key: start.heading
# line: 8
# column: 3
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start:
  heading: 90
  position: [0, 0, -2]
