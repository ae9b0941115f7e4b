# Steady sideslip, fault-free: the lateral false-alarm manoeuvre of Van Eykeren & Chu ("lateral maneuvers
# including substantial side slipping"). The Boeing 747 at low speed (Mach 0.3, 5 000 ft), wings
# held level with the aileron, 6 deg of sideslip held 15 s, with a rudder doublet on top.
aircraft: ../aircraft/b747.yaml
# 180 kt CAS at 5 000 ft is below the clean 747's minimum speed in this model (clean CL_max 1.0):
# flaps 20, as a crew flies it there.
configuration: {initial: flaps_20}
initial: {altitude_ft: 5000, mach: 0.3, heading_deg: 0, trim: level}
duration_s: 90
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
manoeuvres:
  - {type: sideslip, start_s: 10, target_beta_deg: 6, hold_s: 15}
controls:
  - {channel: rudder, shape: doublet, start_s: 20, width_s: 1.0, amplitude_deg: 2}
