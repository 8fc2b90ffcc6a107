# expect: garbage_bytes.obj: cannot read the mesh
# key: obstacles[0].file
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: junk, type: mesh, file: ../malformed_meshes/garbage_bytes.obj}
