# expect: expected a positive number, got -5
# key: simulation.duration
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation:
  duration: -5
