# expect: expected a physics step of at most 0.1 s
# key: simulation.dt
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation:
  duration: 10
  dt: 0.5
