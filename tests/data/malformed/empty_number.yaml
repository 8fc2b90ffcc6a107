# expect: expected a number, got nothing
# key: simulation.duration
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation:
  duration:
  dt: 0.001
