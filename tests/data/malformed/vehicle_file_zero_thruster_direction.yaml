# expect: expected a non-zero vector
# file: vehicles/zero_thruster_direction.yaml
# key: thrusters[1].direction
# line: 8
vehicle: {file: ../vehicles/zero_thruster_direction.yaml}
