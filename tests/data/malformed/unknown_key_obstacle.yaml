# expect: unknown key
# key: obstacles[1].radius
# line: 11
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: ball, type: sphere, center: [3, 0, -2], radius: 0.5}
  - name: wall
    type: wall
    point: [2, 0, 0]
    normal: [-1, 0, 0]
    radius: 1
