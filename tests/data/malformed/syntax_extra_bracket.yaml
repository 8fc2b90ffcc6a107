# expect: YAML syntax error
# line: 6
# column: 23
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start:
  position: [0, 0, -2]]
  heading_deg: 0
