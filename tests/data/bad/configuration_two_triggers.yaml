# Bad flight: a lever move with two triggers (a time and a speed).
aircraft: ../../../scenarios/aircraft/b747.yaml
initial: {altitude_ft: 5000, mach: 0.3}
duration_s: 60
configuration:
  initial: flaps_20
  changes:
    - {at_s: 10, cas_above_kt: 230, setting: clean}
