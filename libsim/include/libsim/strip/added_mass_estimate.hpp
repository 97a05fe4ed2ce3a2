#pragma once
// Strip-theory estimates of the hydrodynamic mass matrix, named as the vessel file's terms
// (DESIGN.md section 3: `Zwdot`, `Mqdot`, `Yvdot`, `Kpdot`, ...; F_jdot = dF/d(nu_dot_j) =
// -A(F, j)), at rest and at the running attitude of each speed, so that a vessel file can carry
// them as estimated terms (DESIGN.md section 4: X_udot, Z_wdot, K_pdot, M_qdot, Z_qdot, M_wdot,
// K_rdot = N_pdot, Y_pdot = K_vdot cannot come from sway and yaw captive tests).
//
// What they are: the acceleration-proportional part of the strip model's loads (the added mass
// of the wetted wedge halves, strip_model.hpp), which is what the simulator puts on the
// left-hand side when it integrates the strip model. Heave and pitch are Zarnick's M_a, Q_a, I_a;
// sway, roll and yaw come only through the normals of the V-bottom halves (tan(beta) and the
// panel point), i.e. the lateral added mass of the planing bottom with the flow leaving the
// chines; the sides above the chine carry none (Zarnick's picture at speed). The matrix is
// symmetric, zero in surge (slender-body strip theory has no X_udot), and at zero heel the
// vertical-plane and lateral blocks do not couple. It is not the PMM "added mass" at speed,
// which also holds the lag of the lift (vessels/model233_reference.md section 6).

#include <string>
#include <vector>

#include "libsim/strip/calm_water.hpp"

namespace libsim::strip {

/// One named coefficient [kg, kg m or kg m^2].
struct NamedCoefficient {
  std::string name;  ///< e.g. "Zwdot"
  double value = 0.0;
};

/// The coefficients of an added-mass matrix A that strip theory determines at zero heel, in this
/// order: Zwdot, Zqdot, Mwdot, Mqdot, Yvdot, Ypdot, Yrdot, Kvdot, Kpdot, Krdot, Nvdot, Npdot, Nrdot
/// (value -A(i, j)). The other entries are zero at zero heel by symmetry.
std::vector<NamedCoefficient> AddedMassCoefficients(const Matrix6& added_mass);

/// The strip model's added-mass matrix at one speed.
struct AddedMassAtSpeed {
  double speed = 0.0;              ///< [m/s]; 0 is the floating position at rest
  RunningAttitude attitude;
  Matrix6 added_mass = Matrix6::Zero();
  std::vector<NamedCoefficient> coefficients;
};

/// An estimated term linear in speed over the speeds given, as the vessel file holds it
/// (`coefficients: {"1": at_reference, "dU": slope}`), with the source text for its `source`.
struct EstimatedTerm {
  std::string name;
  double at_reference = 0.0;   ///< least-squares line through the running values, at U_ref
  double slope = 0.0;          ///< per m/s
  std::string source;
};

struct AddedMassEstimate {
  AddedMassAtSpeed at_rest;
  std::vector<AddedMassAtSpeed> at_speeds;
  double reference_speed = 0.0;
  std::vector<EstimatedTerm> linear_in_speed;  ///< empty with fewer than two speeds
};

/// Solves the running attitude at each of `speeds` [m/s] (> 0) and at rest, and evaluates the
/// added mass there. Throws NumericalError naming the speed when an attitude is not found.
AddedMassEstimate EstimateAddedMass(const StripModel& model, const Loading& loading, const std::vector<double>& speeds,
                                    double reference_speed, const PropulsionLine& propulsion);

/// The linear-in-speed terms as entries of a vessel file's `hull.terms` mapping, one per line,
/// indented by `indent` spaces, in the form the vessel files use today:
///   Zwdot: {coefficients: {"1": -25.3, "dU": 0.41}, origin: estimated, source: "..."}
/// "dU" refers to the vessel file's `hull.reference.U_mps`, which must be `reference_speed`.
std::string EstimatedTermsYaml(const AddedMassEstimate& estimate, int indent = 4);

}  // namespace libsim::strip
