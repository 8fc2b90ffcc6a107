# A corridor 0.6 m wide (walls 0.3 m either side of the path) turning 45° to the left 1.0 m
# ahead: the lateral line must find the bend.
name: fig9_corridor
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  - {name: left_wall, type: box, center: [0.5, 0.35, -2], size: [1.0, 0.1, 2]}
  - {name: right_wall, type: box, center: [0.6, -0.35, -2], size: [1.2, 0.1, 2]}
  - {name: end_wall, type: wall, point: [1.3, 0, 0], normal: [-0.7071067811865476, 0.7071067811865476, 0]}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  avoidance: {}
simulation: {duration: 15, dt: 0.001}
