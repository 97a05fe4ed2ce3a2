# KVLCC2 tanker, 1:45.7 model (L = 7.00 m), MMG standard method.
# Source of every number: H. Yasukawa and Y. Yoshimura (2015), "Introduction of MMG standard
# method for ship maneuvering predictions", J. Mar. Sci. Technol. 20:37-52,
# doi:10.1007/s00773-014-0293-y, Tables 1-3 (model L7), as transcribed and cross-checked in
# shared/refdata/kvlcc2_mmg_yasukawa2015 (mmg_parameters.csv, particulars.csv). Two values
# differ between the transcriptions: k_2 (-0.1385 used, as in ShipMMG.jl) and x'_P (-0.48
# used; -0.690 in ShipMMG.jl is aft of the AP). The centre of reference is midship on the
# centre line, as in the MMG equations. The MMG model is horizontal-plane only: heave, roll
# and pitch are frozen. The propeller rate is set for the approach speed (the free-running
# tests ran at the model self-propulsion point).
#
# Which particulars: the MODEL-SCALE column ("model_L7_YY2015") of particulars.csv, the model
# the MMG coefficients were measured on: d = 0.46 m, x_G = 0.25 m, B = 1.27 m, volume
# 3.27 m^3, D_P = 0.216 m, A_R = 0.0539 m^2, H_R = 0.345 m. The full-scale column (320 m
# ship: d = 20.8 m, x_G = 11.2 m, ...) Froude-scaled to this 7 m model gives d = 0.455 m
# (1.1 % less), x_G = 0.245 m (2 % less), D_P = 0.2157 m, A_R = 0.05383 m^2, H_R = 0.3456 m;
# both readings are legitimate, and vessels/kvlcc2_mmg_fullscale_particulars.yaml holds the
# second. With the MMG L*d basis the smaller draught scales every hull force down by 1.1 %.
# Against this file, that one changes the 35 deg turns at 15.5 kn by -0.5 % in transfer,
# -0.3 % in tactical diameter, -0.4 % in steady diameter and -0.02 % in advance, and the
# first-to-starboard zig-zags' overshoots by +0.07 and +0.36 deg (10/10) and +0.10 and +0.19
# deg (20/20) (tests/validation/test_kvlcc2_marin.cpp prints the table).
name: KVLCC2 model L7 (MMG standard method)
source: "Yasukawa and Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52, Tables 1-3"
particulars:
  Lpp_m: 7.00
  beam_m: 1.27
  draught_m: 0.46
  displacement_m3: 3.27
  rho_kgpm3: 1000
  cor_above_baseline_m: 0.46
  service_speed_mps: 1.179        # 15.5 kn full scale, Froude scaled at 1:45.7
mass:
  mass_from_displacement: true
  cg_from_cor_m: [0.25, 0.0, 0.0]   # x_G = 0.25 m forward of midship (3.5 % L)
  radii_of_gyration_m: {kxx: 0.4318, kyy: 1.75, kzz: 1.75}   # kzz = 0.25 L (Table 1); kxx, kyy unused (frozen)
dofs: [surge, sway, yaw]
added_mass_coriolis: mmg_surge_sway
hull:
  nondimensional: mmg_Ld
  reference: {U_mps: 1.179, draught_m: 0.46, trim_deg: 0}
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
    diameter_m: 0.216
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
    area_m2: 0.0539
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
    propeller_height_ratio: 0.626     # eta = D_P / H_R = 0.216 / 0.345
steering: {max_angle_deg: 35, max_rate_deg_per_s: 15.8}   # 2.34 deg/s full scale
