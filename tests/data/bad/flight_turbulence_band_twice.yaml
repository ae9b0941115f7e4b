# Bad flight: the band's edge given twice, in Hz and in Omega * L.
aircraft: ../../../scenarios/aircraft/rcam.yaml
initial: {altitude_m: 600, tas_mps: 80}
air: {turbulence: {intensity: light, omega_max: 30, max_frequency_hz: 4}}
duration_s: 120
