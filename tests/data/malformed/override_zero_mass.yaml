# expect: expected a positive number, got 0
# key: vehicle.overrides.mass_kg
# line: 6
vehicle:
  file: ../../../worlds/vehicles/snookie.yaml
  overrides: {mass_kg: 0}
