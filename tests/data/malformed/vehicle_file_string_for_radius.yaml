# expect: expected a number, got 'large'
# file: vehicles/string_radius.yaml
# key: geometry.radius
# line: 3
vehicle: {file: ../vehicles/string_radius.yaml}
