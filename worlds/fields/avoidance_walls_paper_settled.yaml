# The paper's detector re-armed by a settled cruise instead of a clock, against the walls of
# avoidance_walls_paper.yaml (the same seed, so the same 200 walls at ±80°; docs/control.md,
# "Steering along the obstacle").
world:
  name: avoidance_walls_paper_settled
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm, detector: paper, rearm: settled}
  simulation: {duration: 120, dt: 0.001}
seed: 21
runs_per_point: 200
start_zone: 0.3
generate:
  - type: walls
    incidence_deg: {uniform: [-80, 80]}
    distance: {uniform: [1.0, 2.0]}
