# expect: the vehicle starts inside or touching obstacle 'rock'
# key: start.position
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start: {position: [3, 0, -2]}
obstacles:
  - {name: far, type: sphere, center: [0, 20, -2], radius: 1}
  - {name: rock, type: mesh, file: ../../../assets/boulder.obj, position: [3.1, 0, -2]}
