# The envelope campaign: every B747 flight of the library, each fault case of both papers begun
# anywhere in the first 80 s of the flight (during the pull-up of pitch-up, the steady sideslip,
# the climbing turn, the initial climb of the take-off through the wind table and its moderate
# turbulence, the 30-minute eastbound cruise), a fault-free set on every flight, 20 Monte Carlo
# samples per flight, every estimator of the default file (and the wind-aware AEKF without its lift
# reference: scenarios/estimators/envelope.yaml). `fdibench report DB --by flight` gives
# its per-flight table: pooled over flights, a failure in one phase of flight hides.
#
# Not yet in it (issue 15, section 1): an approach with flaps, gear and a go-around; the B747
# model on main has no flap or gear configuration yet (README, Status).
# The onset is one distribution for every flight (the campaign format disperses over all flights):
# U(5, 80) s puts it before, during and after each manoeuvre (pitch-up at 10 s, sideslip 10-25 s,
# the turn from 20 s, the take-off's thrust reduction at 40 s, the descent's turn from 60 s in the
# wind gradient).
name: envelope
seed: 20261221
flights:
  - {name: cruise, file: ../flights/cruise.yaml}
  - {name: cruise-east, file: ../flights/cruise-east.yaml}
  - {name: pitch-up, file: ../flights/pitch-up.yaml}
  - {name: sideslip, file: ../flights/sideslip.yaml}
  - {name: climb-turn, file: ../flights/climb-turn.yaml}
  - {name: takeoff-climb, file: ../flights/takeoff-climb.yaml}
  - {name: descent, file: ../flights/descent.yaml}
sensors: ../sensors/default.yaml
estimators: ../estimators/envelope.yaml
dispersions:
  monte_carlo:
    runs: 20
    sampler: latin_hypercube
    draw:
      mass_kg: {uniform: [250000, 300000]}
      xcg_pct_mac: {truncated_normal: [25, 4, 15, 33]}
      sensor_error_scale: {uniform: [0.5, 1.5]}
      fault.onset_s: {uniform: [5, 80]}
fault_cases:
  - {file: ../faults/van-eykeren-chu-case-1.yaml}
  - {file: ../faults/van-eykeren-chu-case-2.yaml}
  - {file: ../faults/van-eykeren-chu-case-3.yaml}
  - {file: ../faults/van-eykeren-chu-case-4.yaml}
  - {file: ../faults/van-eykeren-chu-case-5.yaml}
  - {file: ../faults/van-eykeren-chu-case-6.yaml}
  - {file: ../faults/alcalay-alpha-bias.yaml}
  - {file: ../faults/alcalay-alpha-drift.yaml}
  - {file: ../faults/alcalay-ps-bias.yaml}
  - {file: ../faults/alcalay-ps-drift.yaml}
  - {file: ../faults/alcalay-pt-bias.yaml}
  - {file: ../faults/alcalay-pt-drift.yaml}
  - {file: ../faults/alcalay-tt-bias.yaml}
  - {name: fault-free}
histories: {per_fault_case: 1}
