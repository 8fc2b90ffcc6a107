# Avoidance that lasts, steering along the wall: the walls of avoidance_walls_compensated.yaml
# (the same seed, so the same 200 walls at ±80°), with the compensated detector, the pattern
# estimate, steering along the wall and re-arming once the cruise has settled
# (docs/control.md, "Steering along the obstacle").
world:
  name: avoidance_walls_along
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm, detector: compensated,
                estimator: pattern, steering: along, rearm: settled}
  simulation: {duration: 120, dt: 0.001}
seed: 21
runs_per_point: 200
start_zone: 0.3
generate:
  - type: walls
    incidence_deg: {uniform: [-80, 80]}
    distance: {uniform: [1.0, 2.0]}
