# A vehicle file with a key the loader does not know (geometry.nose_shape).
name: bad_unknown_key
geometry:
  radius: 0.125
  length: 0.74
  nose_shape: round
drag: {c_forward: 0.3, c_side: 0.3}
thrusters:
  - {name: main, position: [-0.3, 0, 0], direction: [1, 0, 0], max_force: 7}
