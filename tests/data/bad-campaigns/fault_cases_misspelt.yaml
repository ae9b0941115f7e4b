seed: 1
flights:
  - {name: cruise, file: ../../../scenarios/flights/cruise.yaml}
sensors: ../../../scenarios/sensors/default.yaml
estimators: ../../../scenarios/estimators/default.yaml
dispersions:
  parametric:
    points: [{altitude_ft: 33000}, {altitude_ft: 37000}]
  monte_carlo:
    runs: 4
    draw: {mass_kg: {uniform: [250000, 330000]}}
fault_case:
  - {file: ../../../scenarios/faults/van-eykeren-chu-case-3.yaml}
  - {name: fault-free}
