# expect: unknown key
# key: obstacles[0].rotation
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: mesh, file: ../../../assets/boulder.obj, position: [3, 0, 0], rotation: [0, 0, 90]}
