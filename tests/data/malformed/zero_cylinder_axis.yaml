# expect: expected a non-zero vector
# key: obstacles[0].axis
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: pole, type: cylinder, center: [1, 1, -2], axis: [0, 0, 0], radius: 0.05, length: 2}
