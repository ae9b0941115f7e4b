# Bad recorded flight: fz_cg in g, the unit left to m/s2
aircraft: ../../../scenarios/aircraft/rcam.yaml
source: {kind: truth_csv, file: truth_fz_in_g.csv}
