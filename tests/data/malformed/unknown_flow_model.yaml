# expect: expected mirror or exact
# expect: got 'panel'
# key: sensors.flow_model
# line: 7
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
sensors:
  flow_model: panel
