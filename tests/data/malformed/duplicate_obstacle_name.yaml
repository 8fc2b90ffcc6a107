# expect: duplicate obstacle name 'rock'
# key: obstacles[1].name
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: sphere, center: [3, 0, -2], radius: 0.5}
  - {name: rock, type: sphere, center: [3, 2, -2], radius: 0.5}
