# Bad recorded flight: fz_cg written as the load factor's sign (+1 g)
aircraft: ../../../scenarios/aircraft/rcam.yaml
source: {kind: truth_csv, file: truth_fz_load_factor_sign.csv}
