# Fridsma's (1969) prismatic planing hull of 20 deg deadrise, model B, as Ghadimi, Dashtimanesh
# and Faghfoor Maghrebi (2013, Table 1) use it for their strip-theory validation: length/beam 5,
# beam over the chines 9 in (0.2286 m, so L = 1.143 m), load coefficient C_Delta = 0.608
# (7.263 kg in fresh water), LCG 62 % of L from the bow, tested at V/sqrt(L) = 6 (knots, feet;
# 5.977 m/s). The LCG is read from the bow as STRIP_THEORY.md section 7 item 9 argues.
# Fridsma's running trim at this condition is about 4 deg.
# Assumed, not in the sources at hand: the VCG (0.30 b = 0.0686 m above the keel), vertical
# sidewalls to 0.15 m, the prismatic form carried to the bow (as Ghadimi et al. model it),
# fresh water at 1000 kg/m^3 and nu = 1.0e-6 m^2/s. The COR is at the CG; design_draught_m (the origin of state z) is the
# even-keel draught that floats the weight, 0.0486 m, found by hand: V = m/rho = 7.263e-3 m^3,
# A = V/L = 6.355e-3 m^2 = b_c h_c + 2 b_c (d - h_c), b_c = 0.1143 m, h_c = b_c tan(20 deg).
name: Fridsma prismatic hull, 20 deg deadrise, model B (LCG 62 % L from the bow)
source: "Fridsma 1969 (Davidson Laboratory report 1275) via Ghadimi et al. 2013 Table 1; VCG and sides assumed"
reference_point: {from_transom_m: 0.434340, above_baseline_m: 0.0686, design_draught_m: 0.0486}
loading: {load_coefficient: 0.608, lcg_from_bow_percent_length: 62, vcg_above_baseline_m: 0.0686}
water: {rho_kgpm3: 1000, kinematic_viscosity_m2ps: 1.0e-6}
prismatic: {length_beam_ratio: 5, chine_beam_m: 0.2286, deadrise_deg: 20, deck_height_m: 0.15}
