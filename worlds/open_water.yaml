# Open water, no obstacles: an open-loop manoeuvre (cruise, turn, dive, stop).
name: open_water
water: {density: 1000, kinematic_viscosity: 1.0e-6, temperature_c: 20}
vehicle: {file: vehicles/snookie.yaml}
start:
  position: [0, 0, -2]   # centre of gravity [m]; depth 2 m
  heading_deg: 0
  velocity: [0.1, 0, 0]  # body frame [m/s]
simulation: {duration: 60, dt: 0.001}
output: {record_interval: 0.01}
schedule:
  - {t: 0, surge: 2.0}                 # cruise: drag balances 2 N at 0.52 m/s
  - {t: 20, surge: 2.0, yaw: 0.15}     # turn left
  - {t: 30, surge: 2.0, heave: -0.5}   # dive
  - {t: 40, thrusters: [-7, -7, -7, -7, 0, 0]}   # full reverse
  - {t: 41, surge: 0}                  # coast to rest
