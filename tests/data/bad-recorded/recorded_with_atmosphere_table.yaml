# Bad recorded flight: ISA offsets that vary with altitude for a recorded flight (its Ps and Ts
# come from constant offsets).
aircraft: ../../../scenarios/aircraft/rcam.yaml
source: {kind: truth_csv, file: truth_minimal.csv}
air:
  atmosphere_table:
    - {altitude_m: 0, delta_isa_K: -36, baro_correction_m: 500}
