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
# Hot-thermistor flow sensors (§III). Eight sensors equidistant on a ring around the nose axis
# (Fig. 5 shows them on the left and right of the nose): polar angle 45° from the tip, azimuths
# 22.5° + k·45° from body +y (left) towards +z (up), so that four sit on the left half and four
# on the right. Each preferred direction runs along the meridian, backwards (the default).
sensors:
  thermistor:
    A: 1.03e-3      # [W/K]
    B: 0.74e-3      # [W/(K (m/s)^n)]
    n: 0.34
    C: 9.0e-5       # [J/K]
    beta: -3090     # [K]
    R0: 2000        # [Ω] at T0
    T0_c: 20        # [°C]
    current: 0.019  # [A]
  array:
    - {name: left_up,      polar_deg: 45, azimuth_deg: 22.5}
    - {name: up_left,      polar_deg: 45, azimuth_deg: 67.5}
    - {name: up_right,     polar_deg: 45, azimuth_deg: 112.5}
    - {name: right_up,     polar_deg: 45, azimuth_deg: 157.5}
    - {name: right_down,   polar_deg: 45, azimuth_deg: 202.5}
    - {name: down_right,   polar_deg: 45, azimuth_deg: 247.5}
    - {name: down_left,    polar_deg: 45, azimuth_deg: 292.5}
    - {name: left_down,    polar_deg: 45, azimuth_deg: 337.5}
# §V-D PD gains (the paper names the controllers, not their gains). Chosen for the linearised
# loops: yaw and pitch μ66 ψ̈ = -kd ψ̇ + kp e with μ66 = 1.644 kg m² give ωn = 1.1 rad/s,
# ζ = 0.69; depth with μ33 = 51.6 kg gives ωn = 0.62 rad/s, ζ = 0.62; roll (no added mass,
# Ixx = 0.239 kg m²) ωn = 2.0 rad/s, ζ = 0.51; speed: a 0.7 s time constant. limit: the
# largest output [N m or N] each loop may ask for.
autopilot:
  roll:  {kp: 1.0,  kd: 0.5,  limit: 2.0}
  pitch: {kp: 2.0,  kd: 2.5,  limit: 3.0}
  yaw:   {kp: 2.0,  kd: 2.5,  limit: 3.0}
  depth: {kp: 20.0, kd: 40.0, limit: 12.0}
  speed: {kp: 50.0, kd: 0.0,  limit: 28.0}
