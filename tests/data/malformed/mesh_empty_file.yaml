# expect: empty.stl: the mesh file is empty
# key: obstacles[0].file
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: mesh, file: ../malformed_meshes/empty.stl, position: [3, 0, 0]}
