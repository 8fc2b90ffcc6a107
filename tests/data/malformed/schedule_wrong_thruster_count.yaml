# expect: expected 6 forces [N], one per thruster, got 4
# key: schedule[1].thrusters
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
schedule:
  - {t: 0, thrusters: [1, 1, 1, 1, 0, 0]}
  - {t: 2, thrusters: [1, 1, 1, 1]}
