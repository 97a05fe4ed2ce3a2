# Delft model 233 (Plante, Toxopeus, Blok and Keuning 1998), the hard-chine planing hull with a
# warped bottom, as stations for the strip theory. Everything here is from the rationale of the
# reference model, vessels/model233_reference.md (sections 1 and 2), which reconstructs the hull
# from the printed particulars; none of it is a measured offset:
#   chine plan (rationale section 1): half-beam 0.62 b_max at the transom rising as a sine to
#     b_max = 0.1835 m at 0.55 L, then b_max (1 - t^3.99) to the stem, t = (s - 0.55 L) / (0.45 L);
#     this gives A_p = 0.459 m^2 with its centroid at 0.4865 L, as the rationale says;
#   deadrise (section 2): beta(s) = 16 deg + 16 deg (s/L)^1.3 (16 deg at the transom, 25 deg at 1 m);
#   keel (section 2): straight to s = 0.90 m, then rising 0.16 m t^2 to the stem, t = (s - 0.9)/0.6;
#   loading (sections 1, 2): 11.5 kg, LCG 0.54 m from the transom, VCG 0.13 m above the baseline;
#   COR 0.326 m forward of the transom and 0.080 m above the baseline, design draught 0.080 m
#   (the vessel file's particulars, so the strip model and model233_reference.yaml share a state).
# NOT in the rationale, assumed here: straight bottom lines between keel and chine, vertical
# sidewalls above the chine up to a deck 0.20 m above the baseline (the tested draughts leave
# 0.1 m or more of freeboard), fresh water (rho 1000 kg/m^3 as the rationale uses). The stations
# are the formulas evaluated every 0.025 m (s in m from the transom); the hull interpolates
# linearly between them.
name: Delft model 233 (reconstructed hull of the reference model)
source: "vessels/model233_reference.md sections 1-2 (chine plan, deadrise, keel, loading); sidewalls assumed"
reference_point: {from_transom_m: 0.326, above_baseline_m: 0.080, design_draught_m: 0.080}
loading: {mass_kg: 11.5, lcg_from_transom_m: 0.54, vcg_above_baseline_m: 0.13}
water: {rho_kgpm3: 1000, kinematic_viscosity_m2ps: 1.0e-6}
stations:
  - {from_transom_m: 0.000, keel_height_m: 0.000000, chine_half_beam_m: 0.113770, deadrise_deg: 16.0000, deck_height_m: 0.20}
  - {from_transom_m: 0.025, keel_height_m: 0.000000, chine_half_beam_m: 0.117088, deadrise_deg: 16.0781, deck_height_m: 0.20}
  - {from_transom_m: 0.050, keel_height_m: 0.000000, chine_half_beam_m: 0.120398, deadrise_deg: 16.1922, deck_height_m: 0.20}
  - {from_transom_m: 0.075, keel_height_m: 0.000000, chine_half_beam_m: 0.123694, deadrise_deg: 16.3257, deck_height_m: 0.20}
  - {from_transom_m: 0.100, keel_height_m: 0.000000, chine_half_beam_m: 0.126966, deadrise_deg: 16.4734, deck_height_m: 0.20}
  - {from_transom_m: 0.125, keel_height_m: 0.000000, chine_half_beam_m: 0.130209, deadrise_deg: 16.6327, deck_height_m: 0.20}
  - {from_transom_m: 0.150, keel_height_m: 0.000000, chine_half_beam_m: 0.133415, deadrise_deg: 16.8019, deck_height_m: 0.20}
  - {from_transom_m: 0.175, keel_height_m: 0.000000, chine_half_beam_m: 0.136576, deadrise_deg: 16.9798, deck_height_m: 0.20}
  - {from_transom_m: 0.200, keel_height_m: 0.000000, chine_half_beam_m: 0.139686, deadrise_deg: 17.1656, deck_height_m: 0.20}
  - {from_transom_m: 0.225, keel_height_m: 0.000000, chine_half_beam_m: 0.142737, deadrise_deg: 17.3584, deck_height_m: 0.20}
  - {from_transom_m: 0.250, keel_height_m: 0.000000, chine_half_beam_m: 0.145722, deadrise_deg: 17.5578, deck_height_m: 0.20}
  - {from_transom_m: 0.275, keel_height_m: 0.000000, chine_half_beam_m: 0.148635, deadrise_deg: 17.7633, deck_height_m: 0.20}
  - {from_transom_m: 0.300, keel_height_m: 0.000000, chine_half_beam_m: 0.151469, deadrise_deg: 17.9745, deck_height_m: 0.20}
  - {from_transom_m: 0.325, keel_height_m: 0.000000, chine_half_beam_m: 0.154217, deadrise_deg: 18.1910, deck_height_m: 0.20}
  - {from_transom_m: 0.350, keel_height_m: 0.000000, chine_half_beam_m: 0.156874, deadrise_deg: 18.4126, deck_height_m: 0.20}
  - {from_transom_m: 0.375, keel_height_m: 0.000000, chine_half_beam_m: 0.159433, deadrise_deg: 18.6390, deck_height_m: 0.20}
  - {from_transom_m: 0.400, keel_height_m: 0.000000, chine_half_beam_m: 0.161889, deadrise_deg: 18.8700, deck_height_m: 0.20}
  - {from_transom_m: 0.425, keel_height_m: 0.000000, chine_half_beam_m: 0.164236, deadrise_deg: 19.1053, deck_height_m: 0.20}
  - {from_transom_m: 0.450, keel_height_m: 0.000000, chine_half_beam_m: 0.166468, deadrise_deg: 19.3449, deck_height_m: 0.20}
  - {from_transom_m: 0.475, keel_height_m: 0.000000, chine_half_beam_m: 0.168581, deadrise_deg: 19.5884, deck_height_m: 0.20}
  - {from_transom_m: 0.500, keel_height_m: 0.000000, chine_half_beam_m: 0.170570, deadrise_deg: 19.8359, deck_height_m: 0.20}
  - {from_transom_m: 0.525, keel_height_m: 0.000000, chine_half_beam_m: 0.172431, deadrise_deg: 20.0870, deck_height_m: 0.20}
  - {from_transom_m: 0.550, keel_height_m: 0.000000, chine_half_beam_m: 0.174158, deadrise_deg: 20.3418, deck_height_m: 0.20}
  - {from_transom_m: 0.575, keel_height_m: 0.000000, chine_half_beam_m: 0.175748, deadrise_deg: 20.6001, deck_height_m: 0.20}
  - {from_transom_m: 0.600, keel_height_m: 0.000000, chine_half_beam_m: 0.177199, deadrise_deg: 20.8618, deck_height_m: 0.20}
  - {from_transom_m: 0.625, keel_height_m: 0.000000, chine_half_beam_m: 0.178505, deadrise_deg: 21.1268, deck_height_m: 0.20}
  - {from_transom_m: 0.650, keel_height_m: 0.000000, chine_half_beam_m: 0.179665, deadrise_deg: 21.3950, deck_height_m: 0.20}
  - {from_transom_m: 0.675, keel_height_m: 0.000000, chine_half_beam_m: 0.180675, deadrise_deg: 21.6663, deck_height_m: 0.20}
  - {from_transom_m: 0.700, keel_height_m: 0.000000, chine_half_beam_m: 0.181534, deadrise_deg: 21.9406, deck_height_m: 0.20}
  - {from_transom_m: 0.725, keel_height_m: 0.000000, chine_half_beam_m: 0.182240, deadrise_deg: 22.2179, deck_height_m: 0.20}
  - {from_transom_m: 0.750, keel_height_m: 0.000000, chine_half_beam_m: 0.182790, deadrise_deg: 22.4980, deck_height_m: 0.20}
  - {from_transom_m: 0.775, keel_height_m: 0.000000, chine_half_beam_m: 0.183184, deadrise_deg: 22.7810, deck_height_m: 0.20}
  - {from_transom_m: 0.800, keel_height_m: 0.000000, chine_half_beam_m: 0.183421, deadrise_deg: 23.0667, deck_height_m: 0.20}
  - {from_transom_m: 0.825, keel_height_m: 0.000000, chine_half_beam_m: 0.183500, deadrise_deg: 23.3551, deck_height_m: 0.20}
  - {from_transom_m: 0.850, keel_height_m: 0.000000, chine_half_beam_m: 0.183500, deadrise_deg: 23.6462, deck_height_m: 0.20}
  - {from_transom_m: 0.875, keel_height_m: 0.000000, chine_half_beam_m: 0.183494, deadrise_deg: 23.9398, deck_height_m: 0.20}
  - {from_transom_m: 0.900, keel_height_m: 0.000000, chine_half_beam_m: 0.183471, deadrise_deg: 24.2360, deck_height_m: 0.20}
  - {from_transom_m: 0.925, keel_height_m: 0.000278, chine_half_beam_m: 0.183410, deadrise_deg: 24.5346, deck_height_m: 0.20}
  - {from_transom_m: 0.950, keel_height_m: 0.001111, chine_half_beam_m: 0.183281, deadrise_deg: 24.8357, deck_height_m: 0.20}
  - {from_transom_m: 0.975, keel_height_m: 0.002500, chine_half_beam_m: 0.183046, deadrise_deg: 25.1392, deck_height_m: 0.20}
  - {from_transom_m: 1.000, keel_height_m: 0.004444, chine_half_beam_m: 0.182660, deadrise_deg: 25.4450, deck_height_m: 0.20}
  - {from_transom_m: 1.025, keel_height_m: 0.006944, chine_half_beam_m: 0.182068, deadrise_deg: 25.7531, deck_height_m: 0.20}
  - {from_transom_m: 1.050, keel_height_m: 0.010000, chine_half_beam_m: 0.181210, deadrise_deg: 26.0635, deck_height_m: 0.20}
  - {from_transom_m: 1.075, keel_height_m: 0.013611, chine_half_beam_m: 0.180013, deadrise_deg: 26.3761, deck_height_m: 0.20}
  - {from_transom_m: 1.100, keel_height_m: 0.017778, chine_half_beam_m: 0.178399, deadrise_deg: 26.6908, deck_height_m: 0.20}
  - {from_transom_m: 1.125, keel_height_m: 0.022500, chine_half_beam_m: 0.176282, deadrise_deg: 27.0078, deck_height_m: 0.20}
  - {from_transom_m: 1.150, keel_height_m: 0.027778, chine_half_beam_m: 0.173566, deadrise_deg: 27.3268, deck_height_m: 0.20}
  - {from_transom_m: 1.175, keel_height_m: 0.033611, chine_half_beam_m: 0.170148, deadrise_deg: 27.6480, deck_height_m: 0.20}
  - {from_transom_m: 1.200, keel_height_m: 0.040000, chine_half_beam_m: 0.165917, deadrise_deg: 27.9712, deck_height_m: 0.20}
  - {from_transom_m: 1.225, keel_height_m: 0.046944, chine_half_beam_m: 0.160753, deadrise_deg: 28.2964, deck_height_m: 0.20}
  - {from_transom_m: 1.250, keel_height_m: 0.054444, chine_half_beam_m: 0.154528, deadrise_deg: 28.6236, deck_height_m: 0.20}
  - {from_transom_m: 1.275, keel_height_m: 0.062500, chine_half_beam_m: 0.147106, deadrise_deg: 28.9528, deck_height_m: 0.20}
  - {from_transom_m: 1.300, keel_height_m: 0.071111, chine_half_beam_m: 0.138343, deadrise_deg: 29.2840, deck_height_m: 0.20}
  - {from_transom_m: 1.325, keel_height_m: 0.080278, chine_half_beam_m: 0.128088, deadrise_deg: 29.6170, deck_height_m: 0.20}
  - {from_transom_m: 1.350, keel_height_m: 0.090000, chine_half_beam_m: 0.116179, deadrise_deg: 29.9520, deck_height_m: 0.20}
  - {from_transom_m: 1.375, keel_height_m: 0.100278, chine_half_beam_m: 0.102448, deadrise_deg: 30.2888, deck_height_m: 0.20}
  - {from_transom_m: 1.400, keel_height_m: 0.111111, chine_half_beam_m: 0.086719, deadrise_deg: 30.6274, deck_height_m: 0.20}
  - {from_transom_m: 1.425, keel_height_m: 0.122500, chine_half_beam_m: 0.068807, deadrise_deg: 30.9679, deck_height_m: 0.20}
  - {from_transom_m: 1.450, keel_height_m: 0.134444, chine_half_beam_m: 0.048518, deadrise_deg: 31.3102, deck_height_m: 0.20}
  - {from_transom_m: 1.475, keel_height_m: 0.146944, chine_half_beam_m: 0.025652, deadrise_deg: 31.6542, deck_height_m: 0.20}
  - {from_transom_m: 1.500, keel_height_m: 0.160000, chine_half_beam_m: 0.000000, deadrise_deg: 32.0000, deck_height_m: 0.20}
