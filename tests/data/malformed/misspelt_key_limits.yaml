# expect: unknown key
# expect: max_speed
# key: simulation.limits.max_sped
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation:
  limits: {max_sped: 10}
