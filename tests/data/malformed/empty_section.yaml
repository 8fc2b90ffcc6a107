# expect: expected a map of keys, got nothing
# key: water
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
water:
start: {position: [0, 0, -2]}
