# The estimators of seed 001's scenarios (campaigns seed-001-*.yaml), side by side on the same
# frames: seed 001's air-data AEKF, seed 000's kinematic AEKF and today's triplex voter. Keys:
# docs/estimators.md; unlisted keys keep their defaults (scenarios/estimators/default.yaml).
estimators:
  # Seed 001: wind, b_CL, dISA, z_C states; its FDI logic on the alpha, Ps, Pt and Tt probes.
  # Defaults of AirdataAekfParams (docs/airdata-aekf.md).
  - {type: airdata_aekf, name: airdata}
  # Seed 000 section 3; it sees the pressure probes through each ADIRU's V_TAS. Its model error
  # for severe turbulence: with the default (light) or the flights' own (moderate) it flags the
  # three vanes 6 s after lift-off in the fault-free climb of seed-001-climb-cruise.yaml (measured:
  # docs/seed-001-results.md; below 1 000 ft the Dryden scale L_w = h puts the gusts' energy at
  # high frequency). Latching, as in seed 000.
  - {type: kinematic_aekf, name: aekf, filter: {model_error: {turbulence: severe}}}
  # Median of three on V_TAS, alpha, beta, default thresholds, latching.
  - {type: triplex_voter, name: voter}
