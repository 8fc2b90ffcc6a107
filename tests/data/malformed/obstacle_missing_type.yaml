# expect: missing; expected one of wall, box, cylinder, sphere
# key: obstacles[0].type
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - name: rock
    center: [3, 0, -2]
    radius: 0.5
