# Approach and go-around: the Boeing 747 from 3 000 ft at 190 kt CAS with flaps 20, descending at
# 3 degrees (900 ft/min) while slowing to 160 kt below 1 500 ft; the crew selects flaps 30 and the
# gear down (b747.yaml's `landing`) as the speed falls through 175 kt, and at 205 s, near 300 ft on
# the way to 200 ft, goes around:
# climb thrust, flaps 20 and the gear up, back to 3 000 ft at 170 kt. Moderate turbulence and a
# headwind that weakens toward the ground (a low-level shear); no runway or ground effect in the
# model (the go-around is flown from 200 ft).
aircraft: ../aircraft/b747.yaml
configuration:
  initial: flaps_20
  changes:
    - {cas_below_kt: 175, setting: landing}
    - {at_s: 205, setting: flaps_20}
initial: {altitude_ft: 3000, tas_kt: 195, heading_deg: 90, trim: level}
air:
  wind_table:
    - {altitude_m: 0, wind_ned_mps: [0, -4, 0]}
    - {altitude_m: 300, wind_ned_mps: [1, -9, 0]}
    - {altitude_m: 1000, wind_ned_mps: [2, -12, 0]}
  turbulence: {model: dryden, intensity: moderate, seed: 6}
duration_s: 300
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
manoeuvres:
  # The 3-degree path at about 165 kt: 4.4 m/s down to 200 ft, the speed falling to 160 kt over the
  # 1 000 ft above 1 500 ft.
  - type: climb
    start_s: 10
    vertical_speed_mps: -4.4
    target_altitude_ft: 200
    cas_schedule:
      - {cas_kt: 160, up_to_altitude_ft: 1500}
      - {cas_kt: 190}
    acceleration_height_ft: 1000
  # Go-around at 205 s: climb thrust, the pitch on 170 kt, back to 3 000 ft.
  - type: climb
    start_s: 205
    transition_s: 5
    throttle: 0.8
    target_altitude_ft: 3000
    cas_schedule:
      - {cas_kt: 170}
