# A flight whose turbulence holds gusts up to 4 Hz instead of the default 2 Hz
# (tests/campaign/turbulence_band_key_test.cpp).
aircraft: ../../scenarios/aircraft/rcam.yaml
initial: {altitude_m: 600, tas_mps: 80}
air: {turbulence: {intensity: light, seed: 3, max_frequency_hz: 4}}
duration_s: 10
