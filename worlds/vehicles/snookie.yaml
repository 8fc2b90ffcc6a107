# Snookie, from "Simulation of the Underwater Vehicle Snookie: Navigating like a Fish" (§II, §V).
# Positions are relative to the hull's geometric centre (the centre of buoyancy), body axes:
# x forward, y left, z up [m].
name: snookie
geometry:
  radius: 0.125   # a: nose and body radius [m] (diameter 25 cm)
  length: 0.74    # L: overall length including both hemispherical ends [m]
# mass_kg is omitted: neutral buoyancy, m = ρπ[4a³/3 + a²(L - 2a)] (≈ 32 kg, §V-A).
cg_offset: [0, 0, 0]   # centre of gravity minus centre of buoyancy [m]; negative z rights the hull
drag:             # eqs (15)-(16); the paper sets both to a sphere's value
  c_forward: 0.3
  c_side: 0.3
# Six thrusters of ±7 N (§II). The paper gives no coordinates; these are read off Fig. 1:
# four forward-facing gondolas in an X pattern at the tail (surge, yaw, pitch) and two vertical
# ones either side of mid-body (heave, roll).
thrusters:
  - {name: upper_left,     position: [-0.25,  0.13,  0.13], direction: [1, 0, 0], max_force: 7}
  - {name: upper_right,    position: [-0.25, -0.13,  0.13], direction: [1, 0, 0], max_force: 7}
  - {name: lower_left,     position: [-0.25,  0.13, -0.13], direction: [1, 0, 0], max_force: 7}
  - {name: lower_right,    position: [-0.25, -0.13, -0.13], direction: [1, 0, 0], max_force: 7}
  - {name: vertical_left,  position: [ 0.00,  0.20,  0.00], direction: [0, 0, 1], max_force: 7}
  - {name: vertical_right, position: [ 0.00, -0.20,  0.00], direction: [0, 0, 1], max_force: 7}
