# Bad flight: ISA offsets both as constants and in a table (the constants would be added unseen).
aircraft: ../../../scenarios/aircraft/rcam.yaml
initial: {altitude_m: 600, tas_mps: 80}
air:
  delta_isa_K: -10
  atmosphere_table:
    - {altitude_m: 0, delta_isa_K: -36, baro_correction_m: 500}
    - {altitude_m: 3000, delta_isa_K: -42, baro_correction_m: 900}
duration_s: 120
