# expect: expected a map of keys, got a list of 2 items
# line: 3
- vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
- start: {position: [0, 0, -2]}
