# expect: expected length >= 2 * radius
# key: vehicle.overrides.geometry.length
# line: 7
vehicle:
  file: ../../../worlds/vehicles/snookie.yaml
  overrides:
    geometry: {length: 0.2}
