# expect: obstacle 'front' (hull clearance
# key: start.position
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start: {position: [0, 0, -2]}
obstacles:
  - {name: front, type: wall, point: [0.37, 0, 0], normal: [-1, 0, 0]}
