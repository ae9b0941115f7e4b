seed: 20140601
flights:
  - {name: cruise, file: ../../../scenarios/flights/cruise.yaml}
  - {name: recorded, file: ../../../scenarios/flights/recorded-cruise.yaml}
sensors: ../../../scenarios/sensors/default.yaml
estimators: ../../../scenarios/estimators/default.yaml
dispersions:
  monte_carlo:
    runs: 4
    draw: {mass_kg: {uniform: [250000, 330000]}}
fault_cases:
  - {name: fault-free}
