# A vehicle file with a word where the radius should be a number.
name: bad_radius
geometry: {radius: large, length: 0.74}
drag: {c_forward: 0.3, c_side: 0.3}
thrusters:
  - {name: main, position: [-0.3, 0, 0], direction: [1, 0, 0], max_force: 7}
