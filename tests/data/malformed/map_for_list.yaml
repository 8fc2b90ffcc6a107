# expect: expected a list, got a map
# key: obstacles
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  name: wall
  type: wall
  point: [2, 0, 0]
  normal: [-1, 0, 0]
