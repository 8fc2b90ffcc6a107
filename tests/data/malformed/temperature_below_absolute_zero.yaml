# expect: expected a temperature above absolute zero
# key: water.temperature_c
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
water:
  density: 1000
  temperature_c: -300
