# expect: expected a non-zero vector
# key: goal.plane.normal
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
goal: {plane: {point: [1, 0, 0], normal: [0, 0, 0]}}
