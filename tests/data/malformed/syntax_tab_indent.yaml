# expect: YAML syntax error
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
water:
	density: 1000
