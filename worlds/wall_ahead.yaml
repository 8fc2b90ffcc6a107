# A wall 1 m ahead of the nose and no avoidance: the hull hits it. A regression world for the
# collision outcome.
name: wall_ahead
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
obstacles:
  - {name: wall, type: wall, point: [1.37, 0, 0], normal: [-1, 0, 0]}
  - {name: pillar, type: cylinder, center: [0.5, 1.5, -2], axis: [0, 0, 1], radius: 0.045, length: 2}
simulation: {duration: 30, dt: 0.001}
schedule:
  - {t: 0, surge: 1.0}
