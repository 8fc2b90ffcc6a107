# expect: unknown key
# expect: temperature_c
# key: water.temprature_c
# line: 7
# column: 24
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
water: {density: 1025, temprature_c: 12}
