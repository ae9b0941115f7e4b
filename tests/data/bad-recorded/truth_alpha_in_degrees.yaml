# Bad recorded flight: alpha in degrees, the unit left to rad
aircraft: ../../../scenarios/aircraft/rcam.yaml
source: {kind: truth_csv, file: truth_alpha_in_degrees.csv}
