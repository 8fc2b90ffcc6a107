# A forest of vertical piles between Snookie and a goal plane 5 m ahead, drawn anew for each
# run: 12 piles 0.05-0.15 m in radius, at least 0.4 m apart, the first metre around the start
# clear. Snookie cruises at 0.1 m/s with the §VI avoidance (the norm criterion) for up to 90 s:
# how often does it get through untouched (`reached`), hit a pile, or run out of time?
world:
  name: cylinder_forest
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  goal: {plane: {point: [5, 0, 0], normal: [1, 0, 0]}}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm}
  simulation: {duration: 90, dt: 0.001}
seed: 2026
runs_per_point: 100
start_zone: 1.0
generate:
  - type: cylinders
    name: pile
    density: 0.5                     # per m² of the region's floor: 12 piles
    radius: {uniform: [0.05, 0.15]}
    region: {min: [0.5, -3, -4], max: [4.5, 3, 0]}   # 4 m tall, 2 m above and below the track
    spacing: 0.4
