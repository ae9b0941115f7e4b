# Bad flight: 180 kt at 5 000 ft in the clean configuration, below its minimum speed: no trim.
aircraft: ../../../scenarios/aircraft/b747.yaml
initial: {altitude_ft: 5000, mach: 0.3}
duration_s: 60
configuration: {initial: clean}
