# expect: unknown key
# key: colour
# line: 6
# column: 1
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
colour: yellow
