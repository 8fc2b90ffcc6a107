# expect: expected a finite number
# key: obstacles[0].position
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: mesh, file: ../../../assets/boulder.obj, position: [3, .nan, 0]}
