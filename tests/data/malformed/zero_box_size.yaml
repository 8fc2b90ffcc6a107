# expect: expected three positive edge lengths
# key: obstacles[0].size
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: crate, type: box, center: [2, 0, -2], size: [1, 0, 1]}
