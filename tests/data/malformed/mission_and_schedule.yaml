# expect: give either `mission` (autopilot) or `schedule` (open loop), not both
# key: mission
# line: 6
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
schedule: [{t: 0, surge: 1}]
mission: {speed: 0.1, depth: 2}
