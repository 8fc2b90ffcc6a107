# The 45° wall of Fig. 9 with the detector's constants drawn for each run: the norm threshold
# from 0.5 to 2 mV (a latin hypercube: each eighth of the range once per criterion) and the
# high-pass filter's time constant from a normal cut to [0.5, 3] s, for each criterion (a grid
# axis): how sensitive is the avoidance to its tuning?
base: ../fig9_wall45.yaml
seed: 7
runs_per_point: 8
vary:
  mission.avoidance.criterion: {grid: [both, norm]}
  mission.avoidance.norm_threshold_mv: {latin_hypercube: [0.5, 2.0]}
  mission.avoidance.filter_tau: {normal: {mean: 1.0, stddev: 0.5, min: 0.5, max: 3.0}}
