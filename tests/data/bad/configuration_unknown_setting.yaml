# Bad flight: 'flaps_30' is not one of the B747's configurations (clean, flaps_20, landing).
aircraft: ../../../scenarios/aircraft/b747.yaml
initial: {altitude_ft: 5000, mach: 0.3}
duration_s: 60
configuration: {initial: flaps_30}
