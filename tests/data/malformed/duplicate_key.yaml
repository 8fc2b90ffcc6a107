# expect: duplicate key
# key: water.density
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
water:
  density: 1000
  density: 1025
