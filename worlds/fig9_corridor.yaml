# A corridor 0.9 m wide (walls 0.45 m either side of the path) closed 1.0 m ahead by a wall at
# 45° that turns it to the left. The lateral line finds the bend; the population vector points
# along the nose (docs/control.md), so the mirrored velocity points nearly straight back and
# Snookie turns round and leaves the corridor the way it came.
#
# Two choices, each with its reason (the test WallAvoidance.TheCorridorIsLeftByTurningRound
# runs the other value too):
# * 0.9 m wide: a hull 0.74 m long turning on the spot sweeps a circle 0.74 m across; between
#   walls 0.6 m apart it cannot turn round at all.
# * reverse_speed 0.05 m/s, a tenth of the paper's 0.5 m/s: turning from 0.5 m/s backwards
#   swings that momentum into a sideslip of 0.055 m/s, which quadratic drag alone takes tens of
#   seconds to damp; its slowly drifting voltages set off the re-armed detector in open water
#   and the second manoeuvre backs the hull into the right wall's end.
name: fig9_corridor
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  - {name: left_wall, type: box, center: [0.5, 0.5, -2], size: [1.0, 0.1, 2]}
  - {name: right_wall, type: box, center: [0.6, -0.5, -2], size: [1.2, 0.1, 2]}
  - {name: end_wall, type: wall, point: [1.3, 0, 0], normal: [-0.7071067811865476, 0.7071067811865476, 0]}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  avoidance: {reverse_speed: 0.05}
simulation: {duration: 30, dt: 0.001}
