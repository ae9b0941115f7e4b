# Bad recorded flight: V_tas in kt (a cruise at 460 kt, 237 m/s), the unit left to m/s
aircraft: ../../../scenarios/aircraft/b747.yaml
source: {kind: truth_csv, file: truth_vtas_in_knots.csv}
