# Boeing 747-100, clean cruise mass (636 636 lb), CG at 0.25 c-bar, 4 x P&W JT9D-3A.
# Data: NASA CR-2144 (Heffley & Jewell 1972), Section IX, read through public transcriptions, and
# the textbooks that reproduce it (Etkin & Reid ch. 6, Caughey Table 5.3, Roskam Part I App. B);
# every number, its source and the disagreements are in docs/b747-data.md (section numbers below).
#
# Axes: CR-2144's body axes are the fuselage reference line (FRL), FRD; alpha is measured from it.
# Structural frame (all *_struct_m): x aft, y right, z up, origin at the leading edge of the mean
# aerodynamic chord on the FRL. The CG is put on the FRL (its height is not in the sources; it
# matters only to the engines' vertical arms, which are given relative to the CG).
name: b747
# CR-2144 Table IX-3, FC 6-10: W = 636 636 lb (Fig IX-1 "Nominal": 636 600 lb).
mass_kg: 288773
# CR-2144 Table IX-3, FC 6-10, body axes: Ix 18.2, Iy 33.1, Iz 49.7 x 10^6 slug ft^2, Ixz 970 056
# slug ft^2 (Fig IX-1 and Roskam agree). ixz is the product of inertia integral(x z dm) in FRD body
# axes, positive here (data doc sect. 6.3; JSBSim's -970000 is the tensor element).
inertia_kgm2: {ixx: 24675887, iyy: 44877574, izz: 67384152, ixz: 1315219}
cg_struct_m: [2.081, 0.0, 0.0]          # 0.25 c-bar (CR-2144 Table IX-3; Etkin App. E)
# Not in the sources. A choice: the IRUs in the main equipment centre below the forward main deck,
# 22 m ahead of and 1.5 m below the CG.
iru_struct_m: [-19.9, 0.0, -1.5]
# Not in the sources. A choice: AoA vanes of ADIRUs 1 and 3 on the left of the nose, 2 on the
# right, ~28 m ahead of the CG (4-5 m behind the nose, as on the 747's forward fuselage); sideslip
# vanes on the lower nose centreline.
air_data_probes:
  aoa_vane_1_struct_m: [-26.0, -2.4, -0.5]
  aoa_vane_2_struct_m: [-26.0, 2.4, -0.5]
  aoa_vane_3_struct_m: [-25.4, -2.4, -0.5]
  sideslip_vane_1_struct_m: [-26.5, -0.3, -2.5]
  sideslip_vane_2_struct_m: [-26.5, 0.3, -2.5]
  sideslip_vane_3_struct_m: [-26.5, 0.0, -2.5]
actuators:
  # CR-2144 gives no deflection limits or actuator dynamics (data doc sect. 6.7); these are choices
  # typical of hydraulic transport surface actuators. Deflections are measured from the tabulated
  # trim (the stabiliser stays at its trim setting). The aileron is CR-2144's delta_a, the sum of
  # the left and right inboard aileron deflections (outboard ailerons' effect included, Table IX-2
  # footnote), with Etkin's sign: +/-40 deg is +/-20 deg per side.
  elevator: {min_deg: -20, max_deg: 20, rate_limit_dps: 30, time_constant_s: 0.1}
  aileron:  {min_deg: -40, max_deg: 40, rate_limit_dps: 60, time_constant_s: 0.1}
  rudder:   {min_deg: -25, max_deg: 25, rate_limit_dps: 30, time_constant_s: 0.1}
engines:
  # 43 500 lbf sea-level static thrust each (AtiSim aircraft.py; JSBSim JT9D-3.xml milthrust), so
  # the throttle is the fraction of it, 0 to 1; idle at 3 % is a choice.
  # Density lapse T ~ sigma^0.75: a choice within the usual 0.7-0.8 for a high-bypass turbofan. The
  # only table found (JSBSim's Aero-Matic JT9D-3) gives 0.275-0.30 of static thrust at 40 000 ft and
  # M 0.8-0.9 (exponent ~0.9), where sigma^0.75 gives 0.35; with that table the 747-100 could not
  # hold CR-2144's tabulated FC 10 (M 0.9, 40 000 ft: ~232 kN needed, ~234 kN available at full
  # rated throttle). No Mach effect on thrust. Lag 1.5 s: a choice (spool-up of a large fan near
  # cruise thrust, of the order of 1-2 s).
  # Positions: lateral and vertical arms from CR-114494 (Hanke & Nordwall 1970) via AtiSim: y 39.6 /
  # 69.4 ft, revised vertical arms 8.3 / 3.1 ft below the CG (p. 19.0-2; the original 14.6 / 5.4 ft
  # average to CR-2144's 10 ft thrust arm LTH). Fore-aft stations from JSBSim's B747.xml (a -400,
  # same engine stations): inboard 8.41 m ahead of the CG, outboard 0.74 m behind.
  # Thrust line 2.5 deg nose-up from the FRL (CR-2144 Table IX-3 XI; Etkin App. E).
  - {position_struct_m: [2.818, -21.153, -0.945], thrust_per_throttle_N: 193498, throttle_min: 0.03,
     throttle_max: 1.0, density_lapse_exponent: 0.75, time_constant_s: 1.5, thrust_inclination_deg: 2.5}
  - {position_struct_m: [-6.326, -12.070, -2.530], thrust_per_throttle_N: 193498, throttle_min: 0.03,
     throttle_max: 1.0, density_lapse_exponent: 0.75, time_constant_s: 1.5, thrust_inclination_deg: 2.5}
  - {position_struct_m: [-6.326, 12.070, -2.530], thrust_per_throttle_N: 193498, throttle_min: 0.03,
     throttle_max: 1.0, density_lapse_exponent: 0.75, time_constant_s: 1.5, thrust_inclination_deg: 2.5}
  - {position_struct_m: [2.818, 21.153, -0.945], thrust_per_throttle_N: 193498, throttle_min: 0.03,
     throttle_max: 1.0, density_lapse_exponent: 0.75, time_constant_s: 1.5, thrust_inclination_deg: 2.5}
aerodynamics:
  model: b747
  # CR-2144 Table IX-3 / Fig IX-2: S 5500 ft^2, b 195.68 ft, c-bar 27.31 ft (Etkin: 511 m^2,
  # 59.64 m, 8.324 m).
  wing_area_m2: 510.967
  span_m: 59.6433
  chord_m: 8.32409
  moment_reference_struct_m: [2.081, 0.0, 0.0]   # CR-2144's derivatives are about the CG at 0.25 c
  alpha_min_deg: -5        # trim refuses below: the data are about alpha 2.4-5.7 deg
  #
  # Flight conditions, in increasing Mach. Each is a local model: coefficient = trim value +
  # derivative x (x - x_trim), in stability axes at the current alpha, rotated to body axes.
  # Between two conditions the local models are blended with a smoothstep weight in Mach (C1, the
  # tabulated derivatives exact at each condition); below the first and above the last the end
  # condition applies alone, its Mach terms extrapolating linearly. There is no altitude or
  # dynamic-pressure schedule (CR-2144's data are for the flexible airframe, data doc sect. 6.16:
  # FC 7 and FC 9 differ at the same Mach).
  # The configurations, by increasing flap (a flight selects one with its `configuration:` lever,
  # README "Flights"): clean (FC 6, 9, 10 blended in Mach), flaps 20 with the gear up (FC 2, the
  # power approach) and flaps 30 with the gear down (FC 1, landing). CR-2144 tabulates no clean
  # condition below M 0.65 and no flaps-20 one above M 0.249: each configuration's end condition
  # extrapolates (its Mach terms linearly). Between two configurations the coefficients blend by
  # the flaps' position; the flaps take configuration_travel_s from one to the next (a choice: the
  # 747's trailing-edge flaps run 0-20 deg in about 40 s and 20-30 deg in about 10 s on the
  # alternate drive; 20 s per step is between the two).
  #
  # All derivatives are per rad, stability axes at the condition's trim alpha, rates as p b/2V,
  # q c/2V, r b/2V; the roll and yaw moment derivatives are unprimed (the simulator's inertia
  # tensor supplies the Ixz coupling). The elevator, aileron and rudder derivatives are per rad of
  # deflection from the tabulated trim. trim values: CL, CD and Cm at the tabulated trim with the
  # surfaces at 0; Cm there is set to 0 (CR-2144 does not tabulate it): the elevator then balances
  # the thrust moment of the engines below the CG (0.3 to 1.1 deg at the tabulated conditions).
  #
  # Not representable: CL_alphadot and Cm_alphadot (the interface has no alpha-dot).
  #  - Cm_alphadot (key pitch.alphadot) is folded into Cm_q: exact for the short-period damping, it
  #    raises the short-period frequency by about 2 % (the term Z_alpha M_alphadot / V of its
  #    characteristic equation), measured on CR-2144's Table IX-4: SP omega_n +1.5 to +2.5 %,
  #    zeta -1.5 to -2.5 % at FC 2, 6, 9, 10.
  #  - CL_alphadot is left out: its sign is disputed (CR-2144 and Etkin negative, Roskam and Caughey
  #    positive; data doc sect. 6.6) and it enters only as 1/(1 - Z_wdot): SP omega_n -0.3 to -1.7 %.
  #    Values for the record: FC 2 -6.7 (IX-2), FC 6 -6.48, FC 9 -4.96 (IX-4; Etkin -5.90),
  #    FC 10 -5.48 (IX-4).
  #  - CY_p, CY_r, CY_delta_a, CD_delta_e, CD_q: zero or not tabulated in every source.
  #
  # Lift curve: straight up to break_alpha_deg, then a parabola tangent to it that reaches
  # lift.max with zero slope (the stall angle follows: break + 2 (CL_max - CL_break) / CL_alpha),
  # then flat. No CL_max or stall angle of the 747-100 was found (data doc sect. 5); the values are
  # estimates, stated per condition. Drag: CD = CD_min + k CL_lin^2 + CD_M (M - M_trim), with
  # CL_lin the straight-line lift of alpha (it keeps rising past the break), k = CD_alpha /
  # (2 CL_alpha CL_trim) and CD_min = CD_trim - k CL_trim^2, so that CD and CD_alpha at the trim are
  # the tabulated ones.
  configuration_travel_s: 20
  # min_cas_kt: the crew's minimum speed in each (a flight may choose its configuration by its
  # initial speed, `configuration: {initial: by_speed}`): about 1.2 times the 1-g stall speed at
  # 300 t, the top of the campaigns' mass range (clean, CL_max 1.0: 189 kt EAS; flaps 20, 2.18:
  # 128 kt; flaps 30, 2.53: 119 kt), rounded: 230, 155 and 145 kt.
  configurations:
    - name: clean
      min_cas_kt: 230
      conditions:
        # --- CR-2144 FC 6, cruise low: 20 000 ft, M 0.65, 674 ft/s, alpha 2.5 deg (Roskam's "Cruise
        # (low)"). CR-2144 prints only the dimensional Tables IX-4 / IX-8 here: Cm_alpha, Cm_alphadot,
        # CL_q, Cm_q, CL_de, Cm_de and every lateral number are those tables made non-dimensional
        # (q-bar 288 lb/ft^2, Table IX-3 inertias; L', N' unprimed; rotated to stability axes at 2.5 deg;
        # data doc sect. 0, recomputed for this file), cross-checked against Roskam (ARO-4050 and
        # ManuelaZQ copies): Cm_alpha -0.980 (R -1.00), Cm_alphadot -3.95 (R -4.0), CL_q 4.99 (R 6.6,
        # disagrees), Cm_q -20.2 (R -20.5), CL_de 0.330 (R 0.32), Cm_de -1.293 (R -1.30); CY_beta -0.879
        # (R -0.90), Cl_beta -0.170 (R -0.160), Cn_beta 0.165 (R 0.160), Cl_p -0.320 (R -0.340), Cn_p
        # -0.037 (R -0.026), Cl_r 0.137 (R 0.130), Cn_r -0.224 (R -0.280, disagrees), Cl_da 0.0124
        # (R 0.013), Cn_da 0.0020 (R 0.0018), CY_dr 0.120 (R 0.120), Cl_dr 0.0100 (R 0.008), Cn_dr -0.100
        # (R -0.100). Where they disagree, CR-2144's tables are used: its mode tables (IX-5, IX-9) were
        # computed from them; Roskam's look like readings of the Mach plots (sect. 6.10).
        # From Roskam alone (CR-2144 has them only on plots): CL 0.40 (W/q S = 0.402), CD 0.025,
        # CL_alpha 4.4 (CR-2144's Z_w implies ~4.5), CD_alpha 0.20 (the polar's CD_min is then 0.0159;
        # Roskam's CD_0 0.0164), CL_M 0.200 and Cm_M 0.020 (Roskam's CLu 0.13 and Cmu 0.013 divided by
        # M), CD_M 0.
        # CL_max 1.0 with the break at 8 deg (stall at 12.6 deg): an estimate of the buffet-limited
        # maximum lift at M 0.65, below the ~1.3 of the clean airplane at low speed.
        - name: cruise low (CR-2144 FC 6)
          mach: 0.65
          alpha_trim_deg: 2.5
          lift:  {trim: 0.40, alpha: 4.4, q: 4.99, mach: 0.200, elevator: 0.330,
                  break_alpha_deg: 8.0, max: 1.0}
          drag:  {trim: 0.025, alpha: 0.20, mach: 0.0}
          pitch: {trim: 0.0, alpha: -0.980, q: -20.2, alphadot: -3.95, mach: 0.020, elevator: -1.293}
          side_force: {beta: -0.879, rudder: 0.120}
          roll:  {beta: -0.170, p: -0.320, r: 0.137, aileron: -0.0124, rudder: 0.0100}
          yaw:   {beta: 0.165, p: -0.0370, r: -0.224, aileron: -0.0020, rudder: -0.100}
        # --- CR-2144 FC 9, nominal cruise: 40 000 ft, M 0.80, 774 ft/s, alpha 4.60 deg; Etkin & Reid
        # ch. 6's B747 (stability axes, via the samberg96, PyFME, AA271a and 16.333 codes).
        # Longitudinal: Etkin, cross-checked against Caughey Table 5.3: CL_alpha 4.92 (C 4.92), CL_q
        # 5.921 (C 6.00), CL_de 0.3648 (C 0.367), Cm_alpha -1.023 (C -1.033), Cm_alphadot -6.314
        # (C -6.41), Cm_q -23.92 (C -24.0), Cm_de -1.444 (C -1.45). CL 0.654 = W/q S (Etkin; Caughey
        # 0.660). CD 0.043: CR-2144 Fig IX-6 read by AtiSim, and Etkin's "CDo = 0.043" (Caughey 0.0415).
        # CD_alpha 0.425: Caughey (Etkin's Cx_alpha = CL - CD_alpha implies 0.435).
        # Mach derivatives from Caughey: CL_M 0.205 (AtiSim's digitisation of the CR-2144 plots and
        # Etkin's Czu / M both give ~0.13: disagree), CD_M 0.0275 (AtiSim 0.025), Cm_M 0.166 (AtiSim
        # 0.175).
        # Lateral: Etkin, identical to 3-4 digits to CR-2144 Table IX-8 unprimed and rotated (sect. 3.4);
        # Etkin's aileron sign.
        # CL_max 1.0 with the break at 7 deg (CL 0.86 there, 1.3 x the cruise CL: the usual 1.3 g
        # buffet-onset margin at cruise altitude), stall at 10.3 deg: estimates.
        - name: cruise (CR-2144 FC 9)
          mach: 0.80
          alpha_trim_deg: 4.60
          lift:  {trim: 0.654, alpha: 4.92, q: 5.921, mach: 0.205, elevator: 0.3648,
                  break_alpha_deg: 7.0, max: 1.0}
          drag:  {trim: 0.043, alpha: 0.425, mach: 0.0275}
          pitch: {trim: 0.0, alpha: -1.023, q: -23.92, alphadot: -6.314, mach: 0.166, elevator: -1.444}
          side_force: {beta: -0.8771, rudder: 0.1146}
          roll:  {beta: -0.2797, p: -0.3295, r: 0.3040, aileron: -0.01368, rudder: 0.006976}
          yaw:   {beta: 0.1946, p: -0.04073, r: -0.2737, aileron: -0.0001973, rudder: -0.1257}
        # --- CR-2144 FC 10, cruise high: 40 000 ft, M 0.90, 871 ft/s, alpha 2.4 deg (Roskam's "Cruise
        # (high)"). Longitudinal: Caughey Table 5.3, cross-checked against Roskam: CL 0.52 (C 0.521;
        # W/q S 0.517), CL_alpha 5.57 (R 5.5), CD_alpha 0.527 (R 0.50), CL_q 6.94 (R 7.8, disagrees;
        # IX-4: 6.87), CL_M -0.278 (R -0.256), CD_M 0.242 (R 0.244), CL_de 0.300 (R 0.30), Cm_alpha -1.613
        # (R -1.60), Cm_alphadot -8.82 (R -9.0), Cm_q -25.1 (R -25.5), Cm_M -0.114 (R -0.100), Cm_de -1.20
        # (R -1.20). CD 0.0427: CR-2144 Fig IX-6 at M 0.9 as digitised by AtiSim (C 0.0415, R 0.045).
        # Lateral: CR-2144 Table IX-8 made non-dimensional, unprimed and rotated (as for FC 6),
        # cross-checked against Roskam and the Lucas-Okamura "Nelson" file (N): CY_beta -0.848 (R -0.90,
        # N -0.85), Cl_beta -0.0949 (R -0.095, N -0.10), Cn_beta 0.210 (R 0.210, N 0.20), Cl_p -0.300
        # (R -0.320, N -0.30), Cn_p 0.0229 (R 0.020; N 0.20 is a slip), Cl_r 0.195 (R 0.200, N 0.20),
        # Cn_r -0.278 (R -0.330, N -0.325: disagree), Cl_da 0.0140 (R 0.014, N 0.014), Cn_da -0.0026
        # (R -0.0028; N +0.003), CY_dr 0.0649 (R 0.060, N 0.075), Cl_dr 0.0055 (R 0.005, N 0.005), Cn_dr
        # -0.0918 (R -0.095, N -0.09); aileron signs changed to Etkin's.
        # CL_max 0.80 with the break at 4 deg (CL 0.68 there, 1.3 x the cruise CL), stall at 6.6 deg:
        # estimates of the buffet-limited lift at M 0.9.
        - name: cruise high (CR-2144 FC 10)
          mach: 0.90
          alpha_trim_deg: 2.4
          lift:  {trim: 0.52, alpha: 5.57, q: 6.94, mach: -0.278, elevator: 0.300,
                  break_alpha_deg: 4.0, max: 0.80}
          drag:  {trim: 0.0427, alpha: 0.527, mach: 0.242}
          pitch: {trim: 0.0, alpha: -1.613, q: -25.1, alphadot: -8.82, mach: -0.114, elevator: -1.20}
          side_force: {beta: -0.848, rudder: 0.0649}
          roll:  {beta: -0.0949, p: -0.300, r: 0.195, aileron: -0.0140, rudder: 0.0055}
          yaw:   {beta: 0.210, p: 0.0229, r: -0.278, aileron: 0.0026, rudder: -0.0918}
    - name: flaps_20
      min_cas_kt: 155
      conditions:
        # --- CR-2144 FC 2, power approach: SL, M 0.249, 278 ft/s, alpha 5.70 deg, W 564 032 lb,
        # flaps 20, gear up, 1.4 Vs (Table IX-2, Fig IX-1). Non-dimensional set: CR-2144 Table IX-2
        # (stability axes) via AtiSim; longitudinal cross-check Caughey Table 5.3 (identical except
        # CL_M, Cm_M: Caughey 0, 0), lateral cross-check the Lucas-Okamura "Nelson" file (identical) and
        # the rotated Table IX-8 (within 1 %). CD_M: not found (Caughey 0).
        # CL_max 2.18 = 1.11 x 1.4^2 (1.4 Vs); break at 14 deg puts the stall at 18.9 deg, the angle of
        # Allerton's 747-400 formula 0.262 + 0.1 flaps rad for flaps 20/30 (shape guidance only).
        # Aileron derivatives: CR-2144 +0.0461 / +0.0064 with the sign changed (Etkin's convention).
        - name: power approach (CR-2144 FC 2)
          mach: 0.249
          alpha_trim_deg: 5.70
          lift:  {trim: 1.11, alpha: 5.70, q: 5.4, mach: -0.81, elevator: 0.338,
                  break_alpha_deg: 14.0, max: 2.18}
          drag:  {trim: 0.102, alpha: 0.66, mach: 0.0}
          pitch: {trim: 0.0, alpha: -1.26, q: -20.8, alphadot: -3.2, mach: 0.27, elevator: -1.34}
          side_force: {beta: -0.96, rudder: 0.175}
          roll:  {beta: -0.221, p: -0.45, r: 0.101, aileron: -0.0461, rudder: 0.007}
          yaw:   {beta: 0.150, p: -0.121, r: -0.30, aileron: -0.0064, rudder: -0.109}
    - name: landing
      min_cas_kt: 145
      conditions:
      # --- CR-2144 FC 1, landing: SL, M 0.198, 221 ft/s (131 KTAS), alpha 8.5 deg, W 564 032 lb,
      # flaps 30, gear down, 1.2 Vs (Etkin App. E Case I; docs/b747-data.md sect. 3.1). Non-dimensional
      # set: CR-2144 Table IX-1 (stability axes) as read in the data doc, cross-checked against Roskam
      # (identical except the sign of CL_alphadot, left out as for every condition) and Table IX-4 made
      # non-dimensional (within 2 %). CD_M: not found (Roskam CDu 0). Aileron derivatives: CR-2144
      # +0.0530 / +0.0083 with the sign changed (Etkin's convention), as for FC 2.
      # CL_max 2.53 = 1.76 x 1.2^2 (1.2 Vs; the data doc derives it, sect. 5); break at 13 deg puts
      # the stall at 19.6 deg: estimates.
      - name: landing (CR-2144 FC 1)
        mach: 0.198
        alpha_trim_deg: 8.5
        lift:  {trim: 1.76, alpha: 5.67, q: 5.65, mach: -1.1, elevator: 0.356,
                break_alpha_deg: 13.0, max: 2.53}
        drag:  {trim: 0.263, alpha: 1.13, mach: 0.0}
        pitch: {trim: 0.0, alpha: -1.45, q: -21.4, alphadot: -3.3, mach: 0.36, elevator: -1.40}
        side_force: {beta: -1.08, rudder: 0.179}
        roll:  {beta: -0.281, p: -0.502, r: 0.195, aileron: -0.0530, rudder: 0.0}
        yaw:   {beta: 0.184, p: -0.222, r: -0.36, aileron: -0.0083, rudder: -0.112}
