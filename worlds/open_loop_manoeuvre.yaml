# An open-loop manoeuvre in open water, for the integrator's accuracy (docs/physics.md): surge,
# heave and yaw for 4 s, then slower surge, sinking, a nose-up couple and the opposite turn.
name: open_loop_manoeuvre
vehicle: {file: vehicles/snookie.yaml}
start: {position: [0, 0, -5], velocity: [0.2, 0, 0]}
schedule:
  - {t: 0, surge: 20, heave: 2, yaw: 0.3}
  - {t: 4, surge: 10, heave: -1.5, pitch: 0.1, yaw: -0.2}
simulation: {duration: 10, dt: 0.001}
