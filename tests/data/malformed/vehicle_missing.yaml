# expect: missing; expected a map with `file` (a vehicle file) or `definition`
# key: vehicle
start: {position: [0, 0, -2]}
simulation: {duration: 5}
