# expect: unknown key
# key: simulation.timestep
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation:
  duration: 5
  timestep: 0.001
