estimators:
  - type: airdata_aekf
    b_cl_tua_s: 5
