# A vehicle file whose second thruster pushes in no direction.
name: bad_zero_direction
geometry: {radius: 0.125, length: 0.74}
drag: {c_forward: 0.3, c_side: 0.3}
thrusters:
  - {name: left, position: [-0.3, 0.1, 0], direction: [1, 0, 0], max_force: 7}
  - name: right
    direction: [0, 0, 0]
    position: [-0.3, -0.1, 0]
    max_force: 7
