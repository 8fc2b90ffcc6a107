# expect: expected start times in increasing order
# key: schedule[2].t
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
schedule:
  - {t: 0, surge: 1}
  - {t: 5, surge: 2}
  - {t: 4, surge: 0}
