# The flight of Alcalay et al.'s Monte Carlo of isolated probe faults (campaign
# alcalay-isolated-faults.yaml; Alcalay et al. Figs. 6-7: the largest CAS and AoA errors by Mach and
# configuration): the Boeing 747 level at one flight point, which the campaign replaces by each of
# its points over the envelope (altitude and Mach), with the autopilot holding altitude, speed and
# heading, a turn in the middle.
#  - 300 s: 120 s for the filters to settle before the faults (onset 120 s in the fault files),
#    180 s of fault.
#  - A 25-degree turn from 180 to 240 s (60 s held): the load factor of 1.1 changes the lift
#    equation's n_z and alpha while a fault acts, as the paper's recorded flights do with the
#    pilots' orders; in straight and level flight the lift bias b_CL and an alpha or pressure
#    error would meet one flight condition only.
#  - Wind 12 m/s from the north-west, light turbulence (the paper's Monte Carlo runs on "real
#    flight data", of which Alcalay et al. section 4 shows one strongly perturbed flight; light keeps
#    the table about the faults).
#  - Atmosphere: a cold day, dISA -20 K, z_C 300 m, constant (the varying profile is the
#    successive-fault flight's, alcalay-climb-cruise.yaml).
aircraft: ../aircraft/b747.yaml
# The crew's configuration at each flight point's speed (b747.yaml min_cas_kt): flaps 20 below
# 230 kt CAS, clean above.
configuration: {initial: by_speed}
initial: {altitude_ft: 20000, mach: 0.6, heading_deg: 80, trim: level}
air:
  delta_isa_K: -20
  baro_correction_m: 300
  wind_ned_mps: [-8, 9, 0]
  turbulence: {model: dryden, intensity: light, seed: 5}
duration_s: 300
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
manoeuvres:
  - {type: turn, start_s: 180, bank_deg: 25, hold_s: 60}
