seed: 20140601
flights:
  - {name: approach, file: ../../../scenarios/flights/approach.yaml}
sensors: ../../../scenarios/sensors/default.yaml
estimators: ../../../scenarios/estimators/default.yaml
dispersions:
  monte_carlo:
    runs: 4
    draw: {cm_alpha_scale: {uniform: [0.9, 1.1]}}
fault_cases:
  - {name: fault-free}
