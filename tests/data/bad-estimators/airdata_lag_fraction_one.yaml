# k = 1 would let a steady drift lag by a whole sigma of the probe: the random walk would not follow
estimators:
  - type: airdata_aekf
    lag_fraction: 1
