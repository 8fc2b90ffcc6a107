# expect: expected a positive number, got -0.5
# key: obstacles[1].radius
# line: 10
# column: 13
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: wall, type: wall, point: [2, 0, 0], normal: [-1, 0, 0]}
  - name: ball
    type: sphere
    radius: -0.5
    center: [3, 1, -2]
