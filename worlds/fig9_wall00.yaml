# Fig. 9 variant: the wall at 0° incidence (the angle between the heading and the wall's
# normal; 0° is head-on). As worlds/fig9_wall45.yaml otherwise: start at (0, 0) at 0.1 m/s,
# the wall's plane crossing the initial heading 1.0 m ahead.
name: fig9_wall00
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  - {name: wall, type: wall, point: [1.0, 0, 0], normal: [-1.0, 0.0, 0]}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  # The paper's double criterion cannot see an obstacle straight ahead: the symmetric sensor
  # ring sees every voltage change alike, so the pairwise difference never passes 1 mV and
  # the vehicle collides (docs/control.md; `criterion: both` shows it). The norm alone sees it.
  avoidance: {criterion: norm}
simulation: {duration: 15, dt: 0.001}
