# KVLCC2 tanker, MMG standard method, with the FULL-SCALE particulars of the 320 m ship
# Froude-scaled to a 7.00 m model (lambda = 320 / 7 = 45.714): the second reading of
# shared/refdata/kvlcc2_mmg_yasukawa2015/particulars.csv ("full_scale" column), for a user who
# compares with full-scale numbers and wants the ship's own draught and centre of gravity.
# Every MMG coefficient (non-dimensional, L*d basis), position ratio (x'_P, x'_R, x'_H, l'_R),
# K_T polynomial, wake and flow-straightening factor is that of vessels/kvlcc2_mmg.yaml, which
# uses the model-scale column (Yasukawa and Yoshimura 2015, Table 1, model L7) and says what
# the two readings change. Scaled here from the full-scale column:
#   B 58.0 m, d 20.8 m, volume 312 600 m^3, x_G 11.2 m, D_P 9.86 m, H_R 15.80 m, A_R 112.5 m^2,
#   U0 15.5 kn; the steering gear keeps the free-running model's 15.8 deg/s (2.34 deg/s full
#   scale, 15.82 at this lambda).
# Source of the coefficients: H. Yasukawa and Y. Yoshimura (2015), J. Mar. Sci. Technol.
# 20:37-52, Tables 1-3, as in vessels/kvlcc2_mmg.yaml.
name: KVLCC2 model L7 (MMG standard method, full-scale particulars scaled to 7 m)
source: "Yasukawa and Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, Tables 1-3"
particulars:
  Lpp_m: 7.00
  beam_m: 1.26875                 # 58.0 m / lambda
  draught_m: 0.455                # 20.8 m / lambda
  displacement_m3: 3.27215        # 312 600 m^3 / lambda^3
  rho_kgpm3: 1000
  cor_above_baseline_m: 0.455
  service_speed_mps: 1.17935      # 15.5 kn full scale / sqrt(lambda)
mass:
  mass_from_displacement: true
  cg_from_cor_m: [0.245, 0.0, 0.0]  # x_G = 11.2 m / lambda forward of midship (3.5 % L)
  radii_of_gyration_m: {kxx: 0.4318, kyy: 1.75, kzz: 1.75}   # kzz = 0.25 L (Table 1); kxx, kyy unused (frozen)
dofs: [surge, sway, yaw]
added_mass_coriolis: mmg_surge_sway
hull:
  nondimensional: mmg_Ld
  reference: {U_mps: 1.17935, draught_m: 0.455, trim_deg: 0}
  terms:
    Xudot: {value: -0.022, source: "m'_x = 0.022"}
    Yvdot: {value: -0.223, source: "m'_y = 0.223"}
    Nrdot: {value: -0.011, source: "J'_z = 0.011"}
    X0: {value: -0.022, source: "R'_0 = 0.022 (X'_H = -R'_0 + ...)"}
    Xvv: -0.040
    Xvr: 0.002
    Xrr: 0.011
    Xvvvv: 0.771
    Yv: -0.315
    Yr: 0.083
    Yvvv: -1.607
    Yvvr: 0.379
    Yvrr: -0.391
    Yrrr: 0.008
    Nv: -0.137
    Nr: -0.049
    Nvvv: -0.030
    Nvvr: -0.294
    Nvrr: 0.055
    Nrrr: -0.013
restoring:
  model: hydrostatic
damping: {kappa_heave: 0.5, kappa_roll: 0.40, kappa_pitch: 0.60}
propellers:
  - name: propeller
    diameter_m: 0.215688            # 9.86 m / lambda
    position_m: [-3.36, 0.0, 0.0]     # x'_P = -0.48
    KT: [0.2931, -0.2753, -0.1385]
    thrust_deduction: 0.220
    wake_fraction: 0.40
    wake_C1: 2.0
    wake_C2_plus: 1.6
    wake_C2_minus: 1.1
    rate_rps: 0                       # set for the approach speed
rudders:
  - name: rudder
    area_m2: 0.0538330              # 112.5 m^2 / lambda^2
    lift_gradient_per_rad: 2.747      # 6.13 Lambda / (Lambda + 2.25), Lambda = 1.827
    position_m: [-3.50, 0.0, 0.0]     # x'_R = -0.5
    resistance_deduction: 0.387
    hull_force_factor: 0.312
    hull_force_x_m: -3.248            # x'_H = -0.464
    flow_straightening_plus: 0.640
    flow_straightening_minus: 0.395
    effective_x_m: -4.97              # l'_R = -0.710
    propeller: propeller
    wake_ratio: 1.09                  # epsilon
    slipstream_kappa: 0.50
    propeller_height_ratio: 0.624051  # eta = D_P / H_R = 9.86 / 15.80 (full scale)
steering: {max_angle_deg: 35, max_rate_deg_per_s: 15.8}   # 2.34 deg/s full scale
