# Fig. 9: Snookie cruising at 0.1 m/s from (0, 0) towards a wall at 45° incidence (the angle between heading and wall normal), detecting it
# with the lateral line and avoiding it (§VI). The wall passes 1.0 m ahead of the start along
# the initial heading: its plane contains (1.0, 0, 0) and its normal makes 45° with -x.
name: fig9_wall45
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  - {name: wall, type: wall, point: [1.0, 0, 0], normal: [-0.7071067811865476, 0.7071067811865476, 0]}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  avoidance: {}          # the paper's parameters (docs/control.md)
simulation: {duration: 15, dt: 0.001}
