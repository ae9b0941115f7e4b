estimators:
  - type: airdata_aekf
    turbulence: strong
