# expect: unknown key
# expect: geometry
# key: vehicle.overrides.geometri
# line: 8
vehicle:
  file: ../../../worlds/vehicles/snookie.yaml
  overrides:
    geometri: {radius: 0.1}
