# expect: missing; expected `file` (a vehicle file) or `definition`
# key: vehicle.file
# line: 5
vehicle:
  overrides: {mass_kg: 30}
