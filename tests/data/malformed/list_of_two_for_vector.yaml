# expect: expected a list of 3 numbers [x, y, z], got a list of 2 items
# key: start.position
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start:
  position: [0, -2]
