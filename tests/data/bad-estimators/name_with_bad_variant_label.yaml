estimators:
  - type: triplex_voter
    name: "voter[threshold_deg]"
