#pragma once
// Equations of motion of the free-running craft (DESIGN.md section 5):
//
//   (M_RB + sum_m A_m) nu_dot = -C_RB(nu) nu + sum_m F_m(t, x, controls, environment)
//   d(x, y, z)/dt = R_nb(Theta) (u, v, w),  d(phi, theta, psi)/dt = T(Theta) (p, q, r)
//
// F_m and A_m are the force and the acceleration-proportional terms of the vessel's force
// modules (model/force_module.hpp), in the order of Vessel::forces. State vector (12):
// core/state.hpp. The mass matrix is generally not symmetric (the term list's acceleration
// terms): the solve uses LU with partial pivoting on the active degrees of freedom, or, when
// the modules declare that only one or two of its columns change with the state, the inverse
// of a reference mass matrix updated for those columns (Dynamics::MassSolve).
//
// Dynamics is the workspace of runs over one vessel (Pinocchio's Data to the vessel's Model):
// it binds the modules once (their controls, published values and workspaces), holds the
// propulsion set point, and evaluates without allocating. One Dynamics serves one thread.

#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>
#include <string>
#include <vector>

#include "libsim/core/state.hpp"
#include "libsim/model/rigid_body.hpp"
#include "libsim/model/vessel.hpp"

namespace libsim {

/// Generalized forces of each module at the COR, body axes [N, N m], acceleration terms
/// excluded, in the order of Vessel::forces (names: Vessel::forces.Names()).
struct ForceBreakdown {
  std::vector<Vector6> modules;
  Vector6 Total() const;
  /// The force of the module named `module` of `vessel` (the vessel evaluated); throws
  /// std::out_of_range for a name the vessel does not have.
  const Vector6& Of(const Vessel& vessel, std::string_view module) const;
};

/// Names of the force columns of a time series, six per module in the order of
/// Vessel::forces: X_<module>_N, Y_<module>_N, Z_<module>_N, K_<module>_Nm, M_<module>_Nm,
/// N_<module>_Nm (body axes at the COR), matching ForceBreakdown::modules.
std::vector<std::string> ForceColumnNames(const Vessel& vessel);

/// Propeller rates [rev/s] and waterjet gross thrusts [N] in use (the modules' rate and thrust
/// controls, in module order), and the approach speed the waterjet thrust law refers to [m/s].
struct PropulsionSetPoint {
  std::vector<double> propeller_rates;
  std::vector<double> waterjet_thrusts;
  double approach_speed = 0.0;
};

/// One instant of an imposed (captive, prescribed) motion at the COR, body axes.
struct CaptiveState {
  /// Body velocities nu = (u, v, w [m/s], p, q, r [rad/s]).
  Vector6 nu = Vector6::Zero();
  /// Body accelerations nu_dot = (udot, vdot, wdot [m/s^2], pdot, qdot, rdot [rad/s^2]).
  Vector6 nu_dot = Vector6::Zero();
  /// Steering angle delta [rad], > 0 turns the craft to starboard.
  double delta = 0.0;
  /// Heel phi [rad], > 0 starboard down.
  double phi = 0.0;
  /// The draught T [m] at the COR and the trim theta [rad] (bow up > 0) the model is held at.
  HydroCondition condition;
  /// Carriage speed U_c [m/s] (HydroMotion::carriage_speed), for models on the carriage basis.
  double carriage_speed = 0.0;
};

/// Forces of the water and the appendages on a model held on an imposed motion, as a
/// dynamometer would see them without the model's own inertia: each module that acts in
/// captive mode with its acceleration terms (F - A nu_dot), zero for the others (weight, the
/// simulator's restoring springs and damping), in the order of Vessel::forces.
struct CaptiveForces {
  std::vector<Vector6> modules;
  /// Whether each module is propulsion (declares a rate or thrust control).
  std::vector<bool> propulsion;
  Vector6 Total() const;
  /// The total without the propulsion modules (a model towed without propulsion).
  Vector6 WithoutPropulsion() const;
};

/// A control declared by a module when the vessel was bound.
struct ControlInfo {
  std::string name;  ///< "<module>.<quantity>", "steering" for the gear
  ControlKind kind = ControlKind::kSteeringAngle;
  double file_value = 0.0;       ///< the value from the vessel file (0: set for the approach speed)
  double scale_per_speed = 0.0;  ///< order of the value needed per m/s of speed
};

/// How Dynamics solves the mass matrix, chosen at bind from the columns of the modules'
/// acceleration terms that may vary (BindContext::DeclareAddedMass), active dofs only.
enum class MassSolve {
  /// No column varies: the matrix is factorized once and, met again, solved by its inverse.
  kConstant,
  /// One or two columns S vary: M = M0 + E with E zero outside S, where M0 is a reference
  /// mass matrix (the operating point's, Dynamics::SetPropulsion) whose inverse is kept; the
  /// solve is M0^-1 b corrected for E by the Sherman-Morrison-Woodbury formula, with the
  /// |S| x |S| capacitance matrix I + (M0^-1 E)_SS. It falls back to the LU when the
  /// capacitance is ill-conditioned, and takes a new reference when a column outside S
  /// differs from M0's (parameters changed after bind).
  kLowRankUpdate,
  /// More columns vary (a strip-theory module declares all six): LU at every solve.
  kFactorizeEachCall,
};

/// Workspace of runs over a vessel (which must outlive it).
class Dynamics {
 public:
  explicit Dynamics(const Vessel& vessel);
  ~Dynamics();
  Dynamics(const Dynamics&) = delete;
  Dynamics& operator=(const Dynamics&) = delete;

  const Vessel& vessel() const { return vessel_; }

  /// Uses the vessel's rates and thrusts; entries that are 0 ("set for the approach speed")
  /// are solved so that the craft runs straight and steady at `approach_speed` [m/s] with the
  /// rudder at zero. Throws NumericalError if no rate in a wide bracket balances the resistance.
  PropulsionSetPoint PropulsionForApproachSpeed(double approach_speed) const;
  /// The same at the sinkage and trim of `attitude` (z and theta; a settled state).
  PropulsionSetPoint PropulsionForApproachSpeed(double approach_speed, const Vector12& attitude) const;
  void SetPropulsion(const PropulsionSetPoint& set_point);
  const PropulsionSetPoint& propulsion() const { return propulsion_; }
  /// Indices into PropulsionSetPoint::propeller_rates and waterjet_thrusts of the entries the
  /// vessel leaves "set for the approach speed".
  const std::vector<std::size_t>& free_rates() const { return free_rates_; }
  const std::vector<std::size_t>& free_thrusts() const { return free_thrusts_; }
  /// Every control the modules declared; index 0 is the steering angle.
  const std::vector<ControlInfo>& controls() const { return control_info_; }

  /// The waves the modules see (Environment::waves; the strip theory reads them), or nullptr
  /// for calm water (the default). The field must outlive the evaluations.
  void SetWaves(const strip::WaveField* waves) { environment_.waves = waves; }
  const Environment& environment() const { return environment_; }

  /// Module forces at the state for steering angle delta [rad]. The forms without a time
  /// evaluate at t = 0 (nothing depends on time in calm water).
  ForceBreakdown Forces(const Vector12& state, double delta) const;
  ForceBreakdown Forces(double t, const Vector12& state, double delta) const;

  /// Total mass matrix M_RB + sum of the modules' acceleration terms at the state (6 x 6, not
  /// symmetric in general).
  Matrix6 MassMatrix(const Vector12& state, double delta) const;

  /// Body accelerations nu_dot at the state (zero in frozen degrees of freedom).
  Vector6 Accelerations(const Vector12& state, double delta, ForceBreakdown* breakdown = nullptr) const;
  /// The same at time t [s] (the waves' time).
  Vector6 Accelerations(double t, const Vector12& state, double delta, ForceBreakdown* breakdown = nullptr) const;

  /// Time derivative of the 12-state. The modules are evaluated once and the mass matrix is
  /// assembled once.
  Vector12 Derivative(const Vector12& state, double delta, ForceBreakdown* breakdown = nullptr) const;
  /// The same at time t [s] (the waves' time).
  Vector12 Derivative(double t, const Vector12& state, double delta, ForceBreakdown* breakdown = nullptr) const;

  /// Captive mode: the forces along an imposed motion (used by the virtual tank and the fitter).
  CaptiveForces Captive(const CaptiveState& imposed) const;

  /// Straight, upright, at the design draught and trim (the first module's DesignTrim),
  /// surging at `speed` [m/s].
  Vector12 StraightRunningState(double speed) const;

  /// The condition the term-list coefficients are evaluated at for a state.
  HydroCondition ConditionOf(const Vector12& state) const;

  /// Restoring stiffnesses (heave [N/m], roll and pitch [N m/rad]) the modules publish.
  const Eigen::Vector3d& restoring_stiffness() const { return stiffness_; }

  /// How the mass matrix is solved (MassSolve), and the columns the modules declared varying
  /// (bit j for column j, active dofs only).
  MassSolve mass_solve() const { return mass_solve_; }
  unsigned varying_mass_columns() const { return varying_columns_; }

  /// Whether the right-hand side leaves module `index` (of Vessel::forces) out: its force is
  /// exactly zero at every finite state at the current operating point (ForceModule::Vanishes).
  /// Forces and any call given a breakdown still evaluate it.
  bool LeavesOut(std::size_t index) const { return modules_.at(index).vanishes; }

 private:
  class Binder;
  struct Bound {
    const ForceModule* module = nullptr;
    std::unique_ptr<ForceWorkspace> workspace;
    bool added_mass = false;
    bool captive = false;
    bool propulsion = false;
    bool vanishes = false;  // ForceModule::Vanishes at the current operating point
  };
  // Evaluates the modules at `state` with `condition`: the total force into *total, the
  // modules' acceleration terms into *added_mass, each module's force into *per_module (when
  // given). With `imposed` (captive mode) only the modules acting in captive mode, with their
  // acceleration terms applied to it.
  void EvaluateModules(const BodyKinematics& kinematics, double delta, const HydroCondition& condition,
                       const Vector6* imposed, Vector6* total, Matrix6* added_mass,
                       std::vector<Vector6>* per_module) const;
  Vector6 AccelerationsAt(const BodyKinematics& kinematics, double delta, ForceBreakdown* breakdown) const;
  // Solves mass nu_dot = rhs on the active degrees of freedom, reusing the factorization of
  // the previous call when the mass matrix is the same, bit for bit (a term list whose
  // acceleration coefficients do not depend on the condition).
  Vector6 Solve(const Matrix6& mass, const Vector6& rhs) const;
  // MassSolve::kLowRankUpdate: the solve through the reference inverse into *nu_dot; false
  // (nothing written) when the capacitance matrix or the reference is ill-conditioned.
  bool SolveLowRank(const Matrix6& mass, const Vector6& rhs, Vector6* nu_dot) const;
  // Takes `mass` as the reference M0 of the low-rank solve.
  void SetMassReference(const Matrix6& mass) const;
  void ApplyControls(const PropulsionSetPoint& set_point) const;

  const Vessel& vessel_;
  Matrix6 rigid_body_mass_;
  RigidBodyCoriolis rigid_body_coriolis_;
  Environment environment_;
  // The time the modules are evaluated at (ForceContext::t), set by the forms that take one.
  mutable double time_ = 0.0;
  std::vector<Bound> modules_;
  std::vector<ControlInfo> control_info_;
  std::vector<int> rate_controls_, thrust_controls_;
  std::vector<std::size_t> free_rates_, free_thrusts_;
  mutable std::vector<double> controls_;
  mutable std::vector<double> published_;
  mutable double carriage_speed_ = 0.0;  // set during Captive only
  mutable SineCosineCache steering_cache_;  // ForceContext::SteeringSineCosine
  PropulsionSetPoint propulsion_;
  Eigen::Vector3d stiffness_ = Eigen::Vector3d::Zero();
  double design_trim_ = 0.0;
  std::vector<int> active_;
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  mutable bool factorized_ = false;
  mutable Matrix6 factorized_mass_;
  mutable Eigen::PartialPivLU<Matrix6> lu6_;
  mutable Eigen::PartialPivLU<SmallMatrix> lu_active_;
  // The inverse of the active block, embedded in 6 x 6 (zero rows and columns for the fixed
  // dofs), computed from the factorization the second time the same mass matrix is solved.
  mutable bool inverse_known_ = false;
  mutable Matrix6 inverse_;
  // The low-rank solve (MassSolve::kLowRankUpdate): the varying columns, the reference M0
  // and the inverse of its active block embedded in 6 x 6 (zero for the fixed dofs), and
  // whether M0 is well enough conditioned to be used.
  MassSolve mass_solve_ = MassSolve::kConstant;
  unsigned varying_columns_ = 0;
  std::vector<int> varying_;
  std::vector<int> constant_;  // the active columns outside varying_
  mutable Matrix6 reference_mass_;
  mutable Matrix6 reference_inverse_;
  mutable bool reference_usable_ = false;
};

}  // namespace libsim
