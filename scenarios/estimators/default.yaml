# The estimators of the benchmark with their default tuning: every value here is the default
# of its params struct (a test checks that they agree), written out so that a copy of this file is
# a starting point for tuning. Keys: docs/estimators.md.
estimators:
  # Van Eykeren & Chu section 3: adaptive EKF on the kinematic relations; S factor per sensor (eq. 23),
  # 1/S fusion (eq. 24), a sensor flagged when S > threshold.
  - type: kinematic_aekf
    name: aekf
    window: 100              # N of eq. (20), fresh samples of each sensor
    threshold: 10            # T on S (S ~ 1 for a healthy sensor)
    confirm_samples: 1       # M: consecutive scored samples above T (each sensor at its own rate)
    readmit: false           # a flagged sensor stays out for the run
    fusion: fused_measurement  # (a) the fused value is the measurement; or separate_measurements (b)
    exclude_flagged: true
    s_floor: 1               # S* = max(S, s_floor) in eq. (24)
    filter:
      gravity_mps2: 9.80665
      integrator: rk2
      lever_arm_correction: true
      rate_derivative_samples: 8
      lag_compensation: true
      vane_rate_correction: true
      initial_sigma_vtas_mps: 2
      initial_sigma_alpha_deg: 1
      initial_sigma_beta_deg: 1
      initial_sigma_phi_deg: 0.5
      initial_sigma_theta_deg: 0.5
      min_airspeed_mps: 10
      model_error:
        enabled: true
        lag_fraction: 0.5
        gravity_error_mps2: 0.05
        earth_rotation: true
        earth_radius_m: 6.371e6
        turbulence: light

  # Van Eykeren & Chu Fig. 3: the standard EKF, all sensors with equal fixed R, windowed NIS test.
  - type: ekf_chi2
    name: ekf
    window: 100                    # N: samples of the windowed NIS mean
    false_alarm_probability: 0.001 # threshold = chi2_N(1 - p) / N
    confirm_samples: 1
    readmit: false
    exclude_flagged: false         # Fig. 3 keeps every sensor in the filter

  # Today's consolidation: median of three, each sensor against the median.
  - type: triplex_voter
    name: voter
    threshold_deg: 1.5   # alpha, beta: about 9 sigma of the difference of two sensors (0.1 deg
                         # noise, 0.05 deg bias, 0.5 % scale each: docs/sensors.md)
    threshold_mps: 5     # V_TAS (about 10 kt)
    confirm_samples: 51  # M: the disagreement must last 51 frames (0.5 s at 100 Hz)
    readmit: false

  # Alcalay et al.: the air-data AEKF (virtual air-data sensor): wind, b_CL, dISA and z_C states from
  # IRU and GPS, the probes through eq. (5), its FDI logic, the engine's pseudo-measurements when
  # every probe of a quantity is out. Measurement noise from the sensor file; docs/airdata-aekf.md.
  - type: airdata_aekf
    name: airdata
    gravity_mps2: 9.80665
    turbulence: moderate                 # design gusts of the wind random walk (MIL-F-8785C)
    wind_vertical_gradient_per_s: 0.02   # mean-wind shear bound, (m/s)/m
    wind_horizontal_gradient_per_s: 1.0e-4
    lag_fraction: 0.5                    # k: a steady drift may lag by k sigma of one probe
    b_cl_tau_s: 5                        # eq. (2): b_CL first-order Markov, "several seconds"
    b_cl_sigma: 0.1                      # its RMS: the lift model's error
    delta_isa_change_K: 30               # dISA and z_C may change this much ...
    z_c_change_m: 600
    atmosphere_change_s: 1800            # ... over this time (a climb)
    lever_arm_correction: true
    rate_derivative_samples: 8
    vane_rate_correction: true
    use_beta: true
    min_airspeed_mps: 30
    initial_sigma_wind_mps: 3
    initial_sigma_delta_isa_K: 2
    initial_sigma_z_c_m: 50
    reinflate_on_exclusion: true         # P += initial variances when a probe is newly excluded
    fdi:
      enabled: true                      # false: indicators only, no probe is ever excluded
      isolate_by_own_signal: true        # false: an isolation excludes every probe of the quantity

  # Beyond both papers (docs/wind-kinematic-aekf.md): Van Eykeren & Chu's FDI logic on a filter that
  # also knows the wind (NED states aided by the GPS ground velocity, a random walk whose density is
  # the design turbulence's gust rate) and an alpha reference a gust cannot fool (the lift equation
  # of Alcalay et al. eq. (5) from the measured normal load factor, with a slowly varying bias).
  - type: wind_kinematic_aekf
    name: wind
    window: 100
    threshold: 10
    confirm_samples: 1
    readmit: false
    fusion: fused_measurement
    exclude_flagged: true
    s_floor: 1
    windowed_covariance: true    # S = window mean of (nu^2 - H P H^T) / R, each sample its own P
    model_failure_check: true    # every admitted sensor of a channel above T: the model failed
    filter:
      gravity_mps2: 9.80665
      integrator: rk2
      lever_arm_correction: true
      rate_derivative_samples: 8
      lag_compensation: true
      vane_rate_correction: true
      initial_sigma_vtas_mps: 2
      initial_sigma_alpha_deg: 1
      initial_sigma_beta_deg: 1
      initial_sigma_phi_deg: 0.5
      initial_sigma_theta_deg: 0.5
      min_airspeed_mps: 10
      model_error:
        enabled: true
        lag_fraction: 0.5
        gravity_error_mps2: 0.05
        earth_rotation: true
        earth_radius_m: 6.371e6
        turbulence: moderate     # design gusts of the wind states (MIL-F-8785C)
    wind:
      vertical_gradient_per_s: 0.02     # mean-wind shear bound, (m/s)/m
      horizontal_gradient_per_s: 1.0e-4
      initial_sigma_wind_mps: 3
      initial_sigma_psi_deg: 0.5
    lift_reference:
      enabled: true
      bias_sigma: 0.1          # b_L RMS, in C_L
      bias_tau_s: 300          # ... first-order Markov
      manoeuvre_time_s: 1      # b_L may change by the elevator's lift of the pitch acceleration in this time
      lag_chords: 2            # the lift lags a gust by about two chords of travel (plus the vanes' lead)
      min_dynamic_pressure_Pa: 1000
