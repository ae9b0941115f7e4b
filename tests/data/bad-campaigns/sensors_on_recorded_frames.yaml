seed: 20140601
flights:
  - {name: recorded, file: ../recorded/alpha-1-2.yaml}
sensors: ../../../scenarios/sensors/default.yaml
estimators: ../../../scenarios/estimators/default.yaml
dispersions:
  monte_carlo:
    runs: 4
    draw: {alpha_bias_deg: {uniform: [-0.2, 0.2]}}
fault_cases:
  - {name: fault-free}
