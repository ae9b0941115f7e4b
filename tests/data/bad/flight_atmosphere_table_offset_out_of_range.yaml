# Bad flight: a barometric correction beyond the model's +-1000 m in a row of the table.
aircraft: ../../../scenarios/aircraft/rcam.yaml
initial: {altitude_m: 600, tas_mps: 80}
air:
  atmosphere_table:
    - {altitude_m: 0, delta_isa_K: -36, baro_correction_m: 1500}
duration_s: 120
