# expect: expected a finite number, got .inf
# key: simulation.duration
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation: {duration: .inf, dt: 0.001}
