# A vehicle file without its (required) thrusters.
name: bad_no_thrusters
geometry: {radius: 0.125, length: 0.74}
drag: {c_forward: 0.3, c_side: 0.3}
