# expect: missing; expected a list
# file: vehicles/missing_thrusters.yaml
# key: thrusters
vehicle: {file: ../vehicles/missing_thrusters.yaml}
