# expect: truncated_binary.stl: cannot read the mesh
# key: obstacles[0].file
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: plate, type: mesh, file: ../malformed_meshes/truncated_binary.stl}
