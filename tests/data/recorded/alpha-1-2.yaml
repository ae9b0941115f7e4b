# Recorded frames with two AoA vanes only (tests: a fault case on the third is refused).
aircraft: ../../../scenarios/aircraft/b747.yaml
source: {kind: measurements_csv, file: alpha-1-2.csv}
