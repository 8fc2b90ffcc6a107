# expect: give either `file` or `definition`, not both
# key: vehicle.file
# line: 5
vehicle:
  file: ../../../worlds/vehicles/snookie.yaml
  definition:
    name: inline
    geometry: {radius: 0.125, length: 0.74}
    drag: {c_forward: 0.3, c_side: 0.3}
    thrusters:
      - {name: main, position: [-0.3, 0, 0], direction: [1, 0, 0], max_force: 7}
