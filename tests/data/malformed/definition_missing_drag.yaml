# expect: missing; expected a map of keys
# key: vehicle.definition.drag
vehicle:
  definition:
    name: inline
    geometry: {radius: 0.125, length: 0.74}
    thrusters:
      - {name: main, position: [-0.3, 0, 0], direction: [1, 0, 0], max_force: 7}
