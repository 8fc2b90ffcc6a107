# expect: expected m, cm or mm; got 'inch'
# key: obstacles[0].units
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - {name: rock, type: mesh, file: ../../../assets/boulder.obj, units: inch, position: [3, 0, 0]}
