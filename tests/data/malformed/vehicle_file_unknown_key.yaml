# expect: unknown key
# file: vehicles/unknown_key.yaml
# key: geometry.nose_shape
# line: 6
vehicle: {file: ../vehicles/unknown_key.yaml}
