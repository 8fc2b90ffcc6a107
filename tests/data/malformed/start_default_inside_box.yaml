# expect: the vehicle starts inside or touching obstacle 'crate'
# key: start
# line: 4
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: crate, type: box, center: [0, 0, 0], size: [2, 2, 2]}
