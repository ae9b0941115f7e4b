# A small seed-001 Monte Carlo for the tests of `fdibench plot estimation` (seed 001 Figs. 6-7):
# two flight points of scenarios/campaigns/seed-001-isolated-faults.yaml (one high-lift, one
# clean) x the common Ps bias on probes 1-2 and the Pt bias x the three seed-001 estimators.
name: seed001-estimation
seed: 20180702
flights:
  - {name: level, file: ../../../scenarios/flights/seed-001-level.yaml}
sensors: ../../../scenarios/sensors/default.yaml
estimators: ../../../scenarios/estimators/seed-001.yaml
dispersions:
  parametric:
    points:
      - {altitude_ft: 1500, mach: 0.23}
      - {altitude_ft: 33000, mach: 0.80}
fault_cases:
  - {file: ../../../scenarios/faults/seed-001-ps-bias.yaml, name: ps-bias}
  - {file: ../../../scenarios/faults/seed-001-pt-bias.yaml, name: pt-bias}
  - {name: fault-free}
