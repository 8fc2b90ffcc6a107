# expect: unknown key (expected one of:
# expect: obstacles,
# key: obstacle
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start: {position: [0, 0, -2]}
obstacle:
  - {name: wall, type: wall, point: [2, 0, 0], normal: [-1, 0, 0]}
