# expect: expected true or false, got 'maybe'
# key: simulation.stop_on_contact
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
simulation:
  stop_on_contact: maybe
