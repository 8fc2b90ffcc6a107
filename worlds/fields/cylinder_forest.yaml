# A forest of vertical piles ahead of Snookie, drawn anew for each run: 0.05-0.15 m in
# radius, at least 0.4 m apart, the first metre around the start clear. Snookie cruises at
# 0.1 m/s for 60 s with the §VI avoidance (the norm criterion): how often does it get through
# untouched, and how close does it come?
world:
  name: cylinder_forest
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm}
  simulation: {duration: 60, dt: 0.001}
seed: 2026
runs_per_point: 100
start_zone: 1.0
generate:
  - type: cylinders
    name: pile
    density: 0.5                     # per m² of the region's floor: 24 piles
    radius: {uniform: [0.05, 0.15]}
    region: {min: [0.5, -3, -4], max: [8.5, 3, 0]}   # 4 m tall, 2 m above and below the track
    spacing: 0.4
