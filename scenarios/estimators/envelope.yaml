# The envelope campaign's estimators: every estimator of default.yaml at its defaults (types and
# names only: default.yaml writes the values out), and the wind-aware AEKF once more without its
# lift reference, so that the table shows what each part buys (docs/wind-kinematic-aekf.md).
estimators:
  - {type: kinematic_aekf, name: aekf}
  - {type: ekf_chi2, name: ekf}
  - {type: triplex_voter, name: voter}
  - {type: airdata_aekf, name: airdata}
  - {type: wind_kinematic_aekf, name: wind}
  - {type: wind_kinematic_aekf, name: wind-only, lift_reference: {enabled: false}}
