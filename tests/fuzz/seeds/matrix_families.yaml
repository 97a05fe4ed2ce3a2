# A test matrix with every section and an exclusion, on the linear craft, as a fuzzing seed.
campaign: {name: fuzz seed, facility: virtual basin, scale: 10, centre_of_reference: midship, forces_include_model_inertia: true}
vessel: linear_craft.yaml
seed: 7
facility: {length_m: 142, width_m: 4.22, depth_m: 2.5, max_acceleration_mps2: 1.0, end_margin_m: 5, sampling_rate_Hz: 20}
noise: {force_white_N: 0.1, moment_white_Nm: 0.01, force_low_frequency_N: 0.05, moment_low_frequency_Nm: 0.005,
        low_frequency_time_s: 2, vibration_frequency_Hz: 7.3, force_vibration_N: 0.02, moment_vibration_Nm: 0.002,
        force_zero_drift_N: 0.01, moment_zero_drift_Nm: 0.001, sway_white_m: 1.0e-4, yaw_white_deg: 0.01,
        force_resolution_N: 0.001, moment_resolution_Nm: 0.0001}
model_errors: {quintic_sway: 0.1, added_mass_frequency_slope: 0.05}
static_record_s: 10
matrix:
  - test: pure_sway
    U_mps: [2, 3]
    draught_m: [0.08, 0.09]
    trim_deg: 4
    sway_velocity_amp_mps: [0.1, 0.2]
    freq_radps: [1.0, 1.6]
    periods: 3
    exclude: [{U_mps: 3, draught_m: 0.09}]
  - {test: pure_yaw, U_mps: 3.0, draught_m: 0.08, trim_deg: 4, yaw_rate_amp_radps: 0.08, freq_nondimensional: 0.8, periods: 2}
  - {test: static_drift, U_mps: 3.0, draught_m: 0.08, trim_deg: 4, drift_deg: [-6, 0, 6]}
  - {test: static_heel, U_mps: 3.0, draught_m: 0.08, heel_deg: [5, 10]}
