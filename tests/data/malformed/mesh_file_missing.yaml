# expect: cannot open the mesh file (no such file)
# key: obstacles[0].file
# line: 8
vehicle: {file: ../../../worlds/vehicles/snookie.yaml}
obstacles:
  - name: rock
    type: mesh
    file: no_such_rock.obj
