# expect: give either `point` (with `radius`) or `plane`, not both
# key: goal.plane
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
goal:
  plane: {point: [1, 0, 0], normal: [1, 0, 0]}
  point: [1, 0, 0]
  radius: 1
