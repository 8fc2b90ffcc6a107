# A sweep of cruise speed by detection criterion against a wall drawn at random for each run:
# its incidence uniform in ±80° and its distance along the heading 1-2 m (15 runs per grid
# point, 120 runs). Does the paper's detector, tuned at 0.1 m/s, hold at other speeds? Each
# run starts at 0.1 m/s, and the autopilot takes it to the speed of its grid point.
world:
  name: speed_criterion
  vehicle: {file: ../vehicles/snookie.yaml}
  start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
  mission:
    speed: 0.1
    depth: 2.0
    bearing_deg: 0
    avoidance: {}
  simulation: {duration: 30, dt: 0.001}
seed: 3
runs_per_point: 15
start_zone: 0.3
vary:
  mission.speed: {grid: [0.05, 0.1, 0.15, 0.2]}
  mission.avoidance.criterion: {grid: [both, norm]}
generate:
  - type: walls
    incidence_deg: {uniform: [-80, 80]}
    distance: {uniform: [1.0, 2.0]}
