# Alcalay et al. section 4's flight: lift-off to the start of cruise and on in cruise, for the successive
# pressure-probe faults of scenarios/faults/alcalay-*.yaml (campaign
# scenarios/campaigns/alcalay-successive-faults.yaml; docs/alcalay-results.md). The same Boeing
# 747 climb as takeoff-climb.yaml (its header says what the model has and lacks): take-off thrust,
# V2 + 10 kt to 1 500 ft, 250 kt to 10 000 ft, 300 kt to the crossover, Mach 0.80 at 32 000 ft,
# level after about 18 min; the same winds and moderate turbulence. Two differences:
#
# Length, 2 920 s: the paper's data "span the first 50 minutes of the flight, starting from the
# take-off", with the take-off at t = 80 s of its record, read as a record of 3 000 s: 3 000 - 80
# = 2 920 s after our lift-off (t = 0 here; were the 50 minutes counted from the take-off, 80 s
# more of healthy cruise). Its fault sequence needs at least 2 115 - 80 = 2 035 s (the Pt probes healthy
# again) and the re-validation around 2 120 - 80 = 2 040 s; the 880 s after it show the filter on
# healthy probes again, as the paper's record does (the whole flight: 649 000 right-hand-side
# evaluations, twice the 1 500 s of takeoff-climb.yaml; 21 s wall with its truth CSV).
#
# Atmosphere: dISA and z_C vary with altitude (Alcalay et al. Fig. 9 shows them varying along the
# climb; the paper gives "a dISA around 40 K, a z_C greater than 900 m"). Choices:
#  - dISA negative (the paper prints no sign; +40 K is no weather anywhere on this route):
#    -36 K on the runway (-21 C, a winter day at Iqaluit), -39 to -42 K through the climb.
#  - z_C 500 m on the runway, 900 m from 3 000 m up, 1 000 m at 6 000 m, 950 m at the cruise. Not
#    900 m on the runway (takeoff-climb.yaml's constant): that is 1 124 hPa, above the sensors'
#    1 100 hPa full scale (scenarios/sensors/default.yaml: the probes would read saturated) and
#    above the highest sea-level pressure ever recorded (1 084 hPa); 500 m is 1 075 hPa, a strong
#    Arctic winter high.
#  - The simulator applies Alcalay et al. eqs. (3)-(4) with the offsets at its altitude (the estimator's
#    own model of the air, whose dISA and z_C states should follow the table). That air is not in
#    hydrostatic balance where z_C changes with height: dp/dh departs from -rho g by -12.6 % at
#    most (near the runway, where z_C rises 200 m in 1 500 m), -2 to -8 % above 3 000 m (computed
#    from the rows). Nothing in the simulation needs the balance (no buoyancy); what it means for
#    the filter is a z_C that changes at up to 1 m/s in the climb (0.12 hPa/s of Ps near the
#    ground), a tenth of the slowest fault drift.
#  - Lift-off at 160 kt CAS in this air: 74.8 m/s TAS at 35 ft (the trim's throttle is the
#    take-off thrust, as in takeoff-climb.yaml).
air:
  # dISA and z_C by geopotential altitude (linear between rows, held beyond them); why these
  # numbers: the header. The climb crosses every row; the cruise at 9 754 m sits at
  # -39.5 K / 950 m.
  atmosphere_table:
    - {altitude_m: 0, delta_isa_K: -36, baro_correction_m: 500}
    - {altitude_m: 1500, delta_isa_K: -39, baro_correction_m: 700}
    - {altitude_m: 3000, delta_isa_K: -42, baro_correction_m: 900}
    - {altitude_m: 6000, delta_isa_K: -41, baro_correction_m: 1000}
    - {altitude_m: 9000, delta_isa_K: -39, baro_correction_m: 950}
    - {altitude_m: 10500, delta_isa_K: -40, baro_correction_m: 950}
  # Strong wind, from the north-west at the surface veering west aloft, up to 15 m/s (the paper's
  # 30 kt), with vertical components of up to 0.8 m/s (3-axis); linear between the rows.
  wind_table:
    - {altitude_m: 0, wind_ned_mps: [-4, 4, 0]}
    - {altitude_m: 1000, wind_ned_mps: [-6, 7, 0.5]}
    - {altitude_m: 3000, wind_ned_mps: [-4, 11, -0.5]}
    - {altitude_m: 6000, wind_ned_mps: [-2, 14, 0.8]}
    - {altitude_m: 9000, wind_ned_mps: [2, 15, -0.3]}
    - {altitude_m: 10500, wind_ned_mps: [3, 13, 0]}
  turbulence: {model: dryden, intensity: moderate, seed: 3}
aircraft: ../aircraft/b747.yaml
# Lift-off with flaps 20, the gear already up; the crew retracts the flaps as the climb
# accelerates through 230 kt CAS, toward the 250 kt below 10 000 ft (the clean model's minimum
# speed is near 200 kt CAS at this mass).
configuration:
  initial: flaps_20
  changes:
    - {cas_above_kt: 230, setting: clean}
# Heading 080: Iqaluit toward Toulouse.
initial: {altitude_ft: 35, tas_mps: 74.8, gamma_deg: 9, heading_deg: 80, trim: level}
duration_s: 2920
rate_hz: 100
# The lift-off trim climbs: the altitude hold cannot start from it. The pitch holds the trim's
# attitude until the climb takes over (in 3 s: at the trim the two agree).
autopilot: {altitude_hold: false, speed_hold: true, heading_hold: true}
manoeuvres:
  # Take-off thrust, V2 + 10 kt to the acceleration altitude (1 500 ft), 250 kt below 10 000 ft,
  # then 300 kt to the crossover and Mach 0.80 above it; each acceleration spread over 2 000 ft of
  # climb (the climb rate falls while the speed rises, as the pitch shares the energy).
  - type: climb
    start_s: 0
    transition_s: 3
    throttle: 0.75
    target_altitude_ft: 32000
    cas_schedule:
      - {cas_kt: 160, up_to_altitude_ft: 1500}
      - {cas_kt: 250, up_to_altitude_ft: 10000}
      - {cas_kt: 300}
    mach: 0.80
    acceleration_height_ft: 2000
  # Thrust reduction to climb thrust at about 1 500 ft; the same target and speed schedule.
  - {type: climb, start_s: 40, transition_s: 10, throttle: 0.66, target_altitude_ft: 32000}
