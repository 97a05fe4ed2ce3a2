#pragma once
// Force modules of restoring and damping in heave, roll and pitch: hydrostatic springs, the
// weight (when a fitted term list supplies buoyancy), and linear damping.
//
// Each restoring module publishes its stiffnesses, `stiffness_heave` [N/m], `stiffness_roll`
// and `stiffness_pitch` [N m/rad], which a damping module after it reads.

#include "libsim/model/force_module.hpp"

namespace libsim {

/// Linear springs about the equilibrium (the weight assumed balanced there): heave
/// rho g A_wp, roll rho g Vol GM_T sin(phi), pitch rho g Vol GM_L sin(theta - theta_eq), with
/// rho and Vol from the particulars. Free running only. The heave spring acts along the earth
/// vertical. Vessel file keys: waterplane_area_m2 (>= 0), GM_T_m, GM_L_m,
/// equilibrium_trim_deg, each [0]; an active heave needs A_wp > 0, an active roll GM_T, an
/// active pitch GM_L.
struct HydrostaticRestoring : ForceModuleBase<HydrostaticRestoring> {
  static constexpr const char* kModel = "hydrostatic";
  static constexpr const char* kDefaultName = "restoring";
  double waterplane_area = 0.0;   ///< A_wp [m^2]
  double gm_transverse = 0.0;     ///< GM_T [m]
  double gm_longitudinal = 0.0;   ///< GM_L [m]
  double equilibrium_trim = 0.0;  ///< theta_eq [rad]

  bool ActsInCaptiveMode() const override { return false; }
  std::optional<double> DesignTrim(const Vessel& vessel) const override;
  std::unique_ptr<ForceWorkspace> Bind(BindContext& context) const override;
  void Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                Matrix6* added_mass) const override;
  void VisitParameters(ParameterVisitor& visitor) override;
  std::optional<ModuleProblem> Check(const Vessel& vessel) const override;
  bool Vanishes(const ForceWorkspace* workspace) const override;
  bool operator==(const HydrostaticRestoring&) const = default;
};

/// The weight m g at the CG (vessel mass properties), for a vessel whose term list supplies
/// buoyancy, lift and their draught, trim and heel dependence (running sinkage and trim come
/// out of the model: the `fitted` restoring of the vessel file). Free running only. Its
/// published stiffnesses are those of the term lists before it, by central differences at
/// their reference condition (c_z = -dZ/dT, c_phi = -dK/dphi, c_theta = -dM/dtheta), so that
/// a damping module can scale its coefficients. It designs the craft to run at the first
/// term list's reference trim. No parameters.
struct Weight : ForceModuleBase<Weight> {
  static constexpr const char* kModel = "weight";
  static constexpr const char* kDefaultName = "restoring";

  bool ActsInCaptiveMode() const override { return false; }
  std::optional<double> DesignTrim(const Vessel& vessel) const override;
  std::unique_ptr<ForceWorkspace> Bind(BindContext& context) const override;
  void Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                Matrix6* added_mass) const override;
  void VisitParameters(ParameterVisitor& visitor) override { static_cast<void>(visitor); }
  bool operator==(const Weight&) const = default;
};

/// Linear damping of heave, roll and pitch, b = 2 kappa sqrt((I + A) c), c the sum of the
/// stiffnesses the restoring modules before it publish, I + A the diagonal of the total mass
/// matrix in straight running at the approach speed (Dynamics::SetPropulsion). Heave damping
/// acts on the earth-vertical velocity of the COR (zero in steady trimmed running, where body
/// w is not). Defaults: the reference study's roll and pitch factors (Plante et al. 1998:
/// kappa_phi 0.40, kappa_theta about 0.6, chosen so that a disturbed craft settles in one or
/// two oscillations); the heave factor is this toolkit's choice, of the same order. The
/// simulator's damping: free running only. Vessel file keys: kappa_heave, kappa_roll,
/// kappa_pitch, each >= 0.
struct LinearDamping : ForceModuleBase<LinearDamping> {
  static constexpr const char* kModel = "linear_damping";
  static constexpr const char* kDefaultName = "damping";
  double kappa_heave = 0.50;  ///< fraction of critical damping [-]
  double kappa_roll = 0.40;   ///< [-]
  double kappa_pitch = 0.60;  ///< [-]

  bool ActsInCaptiveMode() const override { return false; }
  std::unique_ptr<ForceWorkspace> Bind(BindContext& context) const override;
  void SetOperatingPoint(const OperatingPoint& point, ForceWorkspace* workspace) const override;
  void Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                Matrix6* added_mass) const override;
  void VisitParameters(ParameterVisitor& visitor) override;
  bool Vanishes(const ForceWorkspace* workspace) const override;
  bool operator==(const LinearDamping&) const = default;
};

}  // namespace libsim
