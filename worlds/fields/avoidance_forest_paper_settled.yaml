# The paper's detector re-armed by a settled cruise instead of a clock, in the forests of
# avoidance_forest_paper.yaml (the same seed, so the same 200 forests; docs/control.md,
# "Steering along the obstacle").
world:
  name: avoidance_forest_paper_settled
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  goal: {plane: {point: [5, 0, 0], normal: [1, 0, 0]}}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm, detector: paper, rearm: settled}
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
