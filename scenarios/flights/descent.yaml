# Descent through a wind gradient with a turn: the Boeing 747, clean, from FL 200 at 300 kt CAS
# (Mach 0.66), descending at 1 500 ft/min on the speed schedule with the autothrottle near idle
# (2 000 ft/min needs less than idle thrust at this speed), through a
# westerly jet that falls from 25 m/s at 6 000 m to 6 m/s at 3 000 m (the gradient the kinematic
# relations have no term for: 11 m/s over the 1 500 m between 6 000 and 4 500 m, 0.06 m/s^2 of wind
# rate at this descent rate),
# a 25-degree turn from 60 to 130 s in it, light turbulence.
aircraft: ../aircraft/b747.yaml
initial: {altitude_ft: 20000, mach: 0.66, heading_deg: 270, trim: level}
air:
  wind_table:
    - {altitude_m: 0, wind_ned_mps: [-2, 4, 0]}
    - {altitude_m: 3000, wind_ned_mps: [-3, 6, 0]}
    - {altitude_m: 4500, wind_ned_mps: [0, 14, 0.2]}
    - {altitude_m: 6000, wind_ned_mps: [3, 25, 0]}
    - {altitude_m: 7000, wind_ned_mps: [3, 26, 0]}
  turbulence: {model: dryden, intensity: light, seed: 5}
duration_s: 240
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
integrator: {rtol: 1.0e-7}
manoeuvres:
  # 1 500 ft/min down toward 10 000 ft at 300 kt CAS (the TAS falls as the air thickens).
  - type: climb
    start_s: 10
    vertical_speed_mps: -7.62
    target_altitude_ft: 10000
    cas_schedule:
      - {cas_kt: 300}
  - {type: turn, start_s: 60, bank_deg: 25, hold_s: 60}
