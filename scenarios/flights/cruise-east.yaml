# Eastbound cruise on the rotating Earth: the Boeing 747 at 35 000 ft, Mach 0.8, heading east at
# 50 deg N, light turbulence. The IRU senses the Earth and transport rates, and the flight feels
# the Eotvos effect (less lift than westbound): the kinematic relations of Van Eykeren & Chu miss those
# terms, which the truth carries. Thirty minutes: over a long cruise the missing terms (the Earth
# and transport rates, 1e-4 rad/s) have time to build up in a filter's state, and a false-alarm
# rate per flight hour is measured over an hour's fraction, not over two minutes.
aircraft: ../aircraft/b747.yaml
earth: {model: rotating, latitude_deg: 50, longitude_deg: 5}
initial: {altitude_ft: 35000, mach: 0.8, heading_deg: 90, trim: level}
air:
  turbulence: {model: dryden, intensity: light, seed: 4}
duration_s: 1800
rate_hz: 100
autopilot: {altitude_hold: true, speed_hold: true, heading_hold: true}
