# Avoidance that lasts, with the compensated detector: a wall drawn for each run at an incidence
# uniform in ±80° and 1-2 m ahead along the heading, two minutes of cruise at 0.1 m/s with the
# norm criterion (the double one cannot see a wall head-on). Its twin spec differs only in the
# detector and draws the same walls (same seed): snookie batch report --compare pairs them
# (docs/control.md, "Evaluation").
world:
  name: avoidance_walls_compensated
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm, detector: compensated}
  simulation: {duration: 120, dt: 0.001}
seed: 21
runs_per_point: 200
start_zone: 0.3
generate:
  - type: walls
    incidence_deg: {uniform: [-80, 80]}
    distance: {uniform: [1.0, 2.0]}
