# expect: cannot open vehicle file
# expect: no_such_vehicle.yaml
# key: vehicle.file
# line: 6
vehicle:
  file: no_such_vehicle.yaml
