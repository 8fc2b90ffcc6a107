# expect: all 3 triangles have zero area
# key: obstacles[0].file
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: sliver, type: mesh, file: ../malformed_meshes/zero_area_only.obj}
