# A vertical cylinder of 9 cm diameter (the drag rig's, Fig. 6) dead ahead, 1.0 m from the nose.
name: fig9_cylinder
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  - {name: pillar, type: cylinder, center: [1.415, 0, -2], axis: [0, 0, 1], radius: 0.045, length: 4}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  # The paper's double criterion cannot see an obstacle straight ahead: the symmetric sensor
  # ring sees every voltage change alike, so the pairwise difference never passes 1 mV and
  # the vehicle collides (docs/control.md; `criterion: both` shows it). The norm alone sees it.
  avoidance: {criterion: norm}
simulation: {duration: 15, dt: 0.001}
