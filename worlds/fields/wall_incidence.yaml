# Walls at incidences 0-80° (the angle between the heading and the wall normal), 1 m ahead
# along the initial heading, as in Fig. 9, with each detection criterion: does the paper's
# controller avoid each? Nothing is drawn at random and the simulator is deterministic, so one
# run per grid point says all (18 runs).
base: ../fig9_wall45.yaml
seed: 1
runs_per_point: 1
vary:
  obstacles[0].normal:             # incidence 0, 10, ..., 80°: [-cos θ, sin θ, 0]
    grid:
      - [-1, 0, 0]
      - [-0.98480775301220802, 0.17364817766693033, 0]
      - [-0.93969262078590843, 0.34202014332566871, 0]
      - [-0.86602540378443871, 0.49999999999999994, 0]
      - [-0.76604444311897801, 0.64278760968653925, 0]
      - [-0.64278760968653936, 0.76604444311897801, 0]
      - [-0.50000000000000011, 0.8660254037844386, 0]
      - [-0.34202014332566882, 0.93969262078590832, 0]
      - [-0.17364817766693041, 0.98480775301220802, 0]
  mission.avoidance.criterion: {grid: [both, norm]}
