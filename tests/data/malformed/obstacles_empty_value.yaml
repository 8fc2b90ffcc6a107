# expect: expected a list, got nothing
# key: obstacles
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
