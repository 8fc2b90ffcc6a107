# expect: expected a positive number, got -1
# key: vehicle.overrides.geometry.radius
# line: 7
vehicle:
  file: ../../../worlds/vehicles/snookie.yaml
  overrides:
    geometry: {radius: -1}
