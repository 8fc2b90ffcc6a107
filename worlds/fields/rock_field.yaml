# Boulders (assets/boulder.obj, about 0.8 m across) scattered at random over a 6 x 6 m patch
# of seabed ahead of Snookie, each turned any way and scaled 0.6-1.4, with a floor 2 m under
# the track; Snookie cruises through at 0.1 m/s with the §VI avoidance for 45 s.
world:
  name: rock_field
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  obstacles:
    - {name: floor, type: wall, point: [0, 0, -4], normal: [0, 0, 1]}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {criterion: norm}
  simulation: {duration: 45, dt: 0.001}
seed: 41
runs_per_point: 50
start_zone: 1.0
generate:
  - type: meshes
    name: rock
    file: ../../assets/boulder.obj
    count: 10
    scale: {uniform: [0.6, 1.4]}
    rotation: random
    region: {min: [0.5, -3, -4], max: [6.5, 3, -0.8]}
    spacing: 0.2
