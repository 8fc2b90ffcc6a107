# Snookie cruising at 0.1 m/s through a field of rocks and pillars (project-made meshes in
# assets/, written by tools/make-assets), with the lateral line and the §VI avoidance on.
name: rocks
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], heading_deg: 0, velocity: [0.1, 0, 0]}
obstacles:
  # The boulder is about 0.8 m across; scaled and turned copies of it.
  - {name: rock_ahead, type: mesh, file: ../assets/boulder.obj, position: [2.2, 0.35, -2.1], rotation_deg: [0, 0, 20]}
  - {name: rock_left, type: mesh, file: ../assets/boulder.obj, position: [1.4, 1.3, -2.3], scale: 1.3, rotation_deg: [10, 0, 75]}
  - {name: rock_low, type: mesh, file: ../assets/boulder.obj, position: [3.2, -0.8, -2.6], scale: [1.5, 1.0, 0.8], rotation_deg: [0, 15, -40]}
  # Pillars 0.3 m wide standing on the floor at z = -4, their rounded tops at z = -2.35
  # (the file is in millimetres).
  - {name: pillar_right, type: mesh, file: ../assets/pillar.stl, units: mm, position: [1.2, -0.9, -4]}
  - {name: pillar_far, type: mesh, file: ../assets/pillar.stl, units: mm, position: [4.0, 0.4, -4], scale: [1, 1, 1.4]}
  - {name: floor, type: wall, point: [0, 0, -4], normal: [0, 0, 1]}
mission:
  speed: 0.1
  depth: 2.0
  bearing_deg: 0
  avoidance: {}          # the paper's parameters (docs/control.md)
simulation: {duration: 40, dt: 0.001}
