# expect: missing; expected `thrusters` or surge/sway/heave/roll/pitch/yaw
# key: schedule[0].thrusters
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
schedule:
  - {t: 3}
