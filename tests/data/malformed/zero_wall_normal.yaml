# expect: expected a non-zero vector
# key: obstacles[0].normal
# line: 9
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - name: wall
    type: wall
    point: [2, 0, 0]
    normal: [0, 0, 0]
