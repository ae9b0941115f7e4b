# Two flights of the library, each flown once fault-free and once with Van Eykeren & Chu case 3:
# the campaign of the tests of `fdibench report --by flight`.
name: two-flights
seed: 20261221
flights:
  - {name: cruise, file: ../../../scenarios/flights/cruise.yaml}
  - {name: sideslip, file: ../../../scenarios/flights/sideslip.yaml}
sensors: ../../../scenarios/sensors/default.yaml
estimators: ../../../scenarios/estimators/default.yaml
fault_cases:
  - {file: ../../../scenarios/faults/van-eykeren-chu-case-3.yaml}
  - {name: fault-free}
