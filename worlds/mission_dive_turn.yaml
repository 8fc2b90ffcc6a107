# The autopilot flying set points: cruise at 0.1 m/s and 2 m depth, dive 0.5 m, turn 90°.
name: mission_dive_turn
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
mission:
  speed: 0.1          # [m/s]
  depth: 2.0          # [m]
  bearing_deg: 0
  control_rate_hz: 100
  changes:
    - {t: 10, depth: 2.5}
    - {t: 30, bearing_deg: 90}
simulation: {duration: 60, dt: 0.001}
