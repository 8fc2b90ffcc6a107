# expect: OBJ: vertex index out of range
# key: obstacles[0].file
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: bad, type: mesh, file: ../malformed_meshes/index_out_of_range.obj}
