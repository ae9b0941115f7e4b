# Climbing turn: the Boeing 747 at 20 000 ft, Mach 0.65 (CR-2144 cruise low), climbing at 2 deg
# to 22 000 ft while turning at 25 deg of bank, then capturing altitude and rolling out.
aircraft: ../aircraft/b747.yaml
initial: {altitude_ft: 20000, mach: 0.65, heading_deg: 0, trim: level}
air:
  turbulence: {model: dryden, intensity: light, seed: 2}
duration_s: 180
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
# rtol 1e-7, as cruise.yaml (which says why): 0.73 times the steps of 1e-8.
# Against RK4 at 1 ms: max |d alpha| 6.4e-9 rad, |d beta| 1.7e-8 rad, |d V_TAS| 1.1e-7 m/s
# (1.3e-9, 8.5e-9 rad and 3.3e-8 m/s at the default 1e-8).
integrator: {rtol: 1.0e-7}
manoeuvres:
  - {type: climb, start_s: 10, gamma_deg: 2, target_altitude_ft: 22000}
  - {type: turn, start_s: 20, bank_deg: 25, hold_s: 60}
