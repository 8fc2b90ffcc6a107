# expect: nan_vertex.stl: vertex 4 is (nan, 0, 0); expected finite coordinates
# key: obstacles[1].file
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: wall, type: wall, point: [5, 0, 0], normal: [-1, 0, 0]}
  - {name: rock, type: mesh, file: ../malformed_meshes/nan_vertex.stl, position: [3, 0, 0]}
