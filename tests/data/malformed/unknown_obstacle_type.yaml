# expect: expected one of wall, box, cylinder, sphere, mesh; got 'cone'
# key: obstacles[0].type
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - name: buoy
    type: cone
    center: [2, 0, -2]
