# expect: expected a number, got 'heavy'
# key: water.density
# line: 7
# column: 12
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
water:
  density: heavy
