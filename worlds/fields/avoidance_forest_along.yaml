# Avoidance that lasts, and the way back: the cylinder forest of avoidance_forest_compensated.yaml
# (the same seed, so the same 200 forests), with the compensated detector, the pattern estimate,
# steering along each pile, re-arming once the cruise has settled, and back on course after a
# metre clear (docs/control.md, "Steering along the obstacle").
world:
  name: avoidance_forest_along
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  goal: {plane: {point: [5, 0, 0], normal: [1, 0, 0]}}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm, detector: compensated,
                estimator: pattern, steering: along, rearm: settled, resume_distance: 1.0}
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
