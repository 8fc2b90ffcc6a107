# expect: expected a positive number, got 0
# key: obstacles[0].scale
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: mesh, file: ../../../assets/boulder.obj, scale: [1, 0, 1], position: [3, 0, 0]}
