# Pitch-up to high angle of attack and back, fault-free: the false-alarm manoeuvre of Van Eykeren & Chu
# ("sudden pitch up maneuvers with high angle-of-attack attitudes"). The Boeing 747 at low speed
# (Mach 0.3, 5 000 ft: CR-2144's approach data, stall near 19 deg) pulled to 12 deg and recovered
# to the held altitude and speed.
aircraft: ../aircraft/b747.yaml
# 180 kt CAS at 5 000 ft is below the clean 747's minimum speed in this model (clean CL_max 1.0):
# flaps 20, as a crew flies it there.
configuration: {initial: flaps_20}
initial: {altitude_ft: 5000, mach: 0.3, heading_deg: 0, trim: level}
duration_s: 90
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
manoeuvres:
  - {type: pitch_up, start_s: 10, target_alpha_deg: 12, hold_s: 4}
