# expect: missing; expected a string
# key: obstacles[0].file
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: mesh, position: [3, 0, 0]}
