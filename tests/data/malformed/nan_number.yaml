# expect: expected a finite number, got .nan
# key: start.position
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
start:
  position: [0, .nan, -2]
