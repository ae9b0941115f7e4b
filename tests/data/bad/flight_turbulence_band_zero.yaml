# Bad flight: a turbulence band with no width.
aircraft: ../../../scenarios/aircraft/rcam.yaml
initial: {altitude_m: 600, tas_mps: 80}
air: {turbulence: {intensity: light, max_frequency_hz: 0}}
duration_s: 120
