# Lift-off to the start of cruise, for Alcalay et al.'s scenario (section 4: from the take-off to the
# beginning of the cruise, in strong 3-axis winds, dISA around 40 K, z_C above 900 m): the Boeing
# 747 climbs as an airliner does, at climb thrust with the pitch on a scheduled speed, to 32 000 ft,
# where it levels off at Mach 0.80 with the autothrottle taking the speed.
#
# Lift-off: a trimmed climb 35 ft above the runway (at 0 m) at V2 + 10 kt. The model's mass is
# b747.yaml's 288 773 kg; below M 0.249 its aerodynamics are CR-2144's power approach (flaps 20,
# gear up), whose CL_max 2.18 puts the 1-g stall at 125 kt CAS, hence V2 = 1.2 Vs = 150 kt and an
# initial climb at 160 kt CAS (72.5 m/s TAS in this atmosphere at 35 ft). The trim at 9 deg of path
# angle needs throttle 0.76 in this wind (take-off thrust). What the model lacks: a runway and
# ground effect, the gear (its drag and its retraction), a flap schedule (the flaps-20 data blend
# into the clean cruise data with Mach between M 0.249 and 0.65, so the "retraction" follows the
# speed), fuel burn, and the thrust's Mach lapse (the density lapse only): the climb is faster
# near the top than a 747-100's (level at 32 000 ft after 18 min).
#
# Atmosphere (Alcalay et al. section 4): dISA = -40 K and z_C = 900 m, constant (the air block has no
# profile of them; the paper's vary along the climb, its Fig. 9). The paper prints no sign for
# dISA; -40 K is a winter day at Iqaluit (-25 C at the surface), where its flight started. With
# them the runway's pressure altitude is -2 950 ft, the crossover (300 kt = M 0.80) is near
# 29 000 ft and the cruise's 32 000 ft (geopotential, as every altitude in this file) is FL 342.
air:
  delta_isa_K: -40
  baro_correction_m: 900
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
initial: {altitude_ft: 35, tas_mps: 72.5, gamma_deg: 9, heading_deg: 80, trim: level}
duration_s: 1500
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
