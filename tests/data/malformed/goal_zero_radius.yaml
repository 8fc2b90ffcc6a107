# expect: expected a positive number
# key: goal.radius
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
goal: {point: [1, 0, 0], radius: 0}
