# expect: expected a number >= 0, got -0.01
# key: output.record_interval
# line: 5
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
output: {record_interval: -0.01}
