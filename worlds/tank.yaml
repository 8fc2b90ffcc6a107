# Snookie swimming along the axis of a cylindrical tank lying on its side, in through its open
# end (project-made meshes in assets/, written by tools/make-assets). The tank's inner radius
# is 0.95 m; its opening faces the start, 1 m ahead, and its bottom is 3.95 m ahead. A pipe
# lies across the way in front of the tank, below the vehicle's path.
name: tank
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  # The tank's axis is its file's z axis: pitch -90° turns it to world -x, so the opening
  # (file z = 3 m) is at x = 4 - 3 = 1 m.
  - {name: tank, type: mesh, file: ../assets/tank.obj, position: [4, 0, -2], rotation_deg: [0, -90, 0]}
  # The pipe (outer radius 0.3 m, 2 m long along its file z axis) along world y, its top 0.2 m
  # below the hull's lowest point.
  - {name: pipe, type: mesh, file: ../assets/pipe.ply, position: [0.6, -1, -2.625], rotation_deg: [-90, 0, 0]}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  avoidance: {}
simulation: {duration: 45, dt: 0.001}
