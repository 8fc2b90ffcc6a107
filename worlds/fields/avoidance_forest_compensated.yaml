# Avoidance that lasts, with the compensated detector: the cylinder forest of cylinder_forest.yaml
# (12 piles 0.05-0.15 m in radius between the start and a goal plane 5 m ahead), for up to two
# minutes. Its twin spec differs only in the detector and draws the same forests (same seed).
world:
  name: avoidance_forest_compensated
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  goal: {plane: {point: [5, 0, 0], normal: [1, 0, 0]}}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm, detector: compensated}
  simulation: {duration: 120, dt: 0.001}
seed: 2026
runs_per_point: 200
start_zone: 1.0
generate:
  - type: cylinders
    name: pile
    density: 0.5
    radius: {uniform: [0.05, 0.15]}
    region: {min: [0.5, -3, -4], max: [4.5, 3, 0]}
    spacing: 0.4
