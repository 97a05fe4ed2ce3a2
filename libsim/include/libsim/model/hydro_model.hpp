#pragma once
// The hydrodynamic term-list model (DESIGN.md section 4): the one implementation that the
// simulator integrates and the fitter regresses.
//
// A model is a list of terms. Each term belongs to one force channel (X Y Z K M N, forces at
// the centre of reference in body axes), multiplies a motion monomial (powers of u v w p q r,
// their absolute values, one acceleration udot..rdot, rudder angle delta, heel phi) by a power
// of the total speed U, and has a coefficient that is itself a small polynomial in the test
// condition:
//
//   F_channel += U^k * m(motion) * sum_b c_b * phi_b(dU, dT, dtheta),
//   dU = U - U_ref [m/s], dT = T - T_ref [m], dtheta = theta - theta_ref [rad],
//
// with phi_b a product of integer powers of dU, dT and dtheta ("1", "dU", "dT*dtheta",
// "dU^2"...). The force is linear in the coefficients c_b, so the regression matrix of the
// fitter is the list of the products U^k m phi_b (see `Regressors`), and simulation and fit
// evaluate the same numbers.
//
// Names follow DESIGN.md section 3 and are parsed into the monomial: force letter, then the
// variables in the order u v w p q r delta phi, `dot` for an acceleration, `a` before a
// variable for its absolute value, `0` for the zero-motion term: `Yv`, `Nr`, `Yvvr` (v^2 r),
// `Yvav` (v|v|), `Yvdot`, `Nrdot`, `Zvdot`, `Kdelta`, `Kphi`, `X0`, `Xuu`.
//
// The default speed power k is the one of the classical prime scaling
// (force = 0.5 rho L^2 U^2 F'(v/U, rL/U, vdot L/U^2, ...)): k = 2 - (number of velocity
// factors, with multiplicity) - 2 (number of acceleration factors). So `Yv` multiplies U v,
// `Yvvv` multiplies v^3 / U, `Yvdot` multiplies vdot, `Ydelta` multiplies U^2 delta, `X0`
// multiplies U^2. A term may declare another k (e.g. 0 for a dimensional Taylor derivative).
//
// Units of a coefficient c_b (SI, DESIGN.md section 3): the channel's unit (N for X Y Z, N m
// for K M N) divided by the units of U^k [(m/s)^k], of the monomial and of the basis function
// phi_b, each factor with its power: u v w [m/s], p q r [rad/s], udot vdot wdot [m/s^2],
// pdot qdot rdot [rad/s^2], delta and phi [rad] (a radian counts as 1); dU [m/s], dT [m],
// dtheta [rad]. With the prime speed powers: `Yv`, `Yvvv`,
// `Ydelta`, `X0`, `Xvv` [N s^2/m^2 = kg/m]; `Yr`, `Nv`, `Kphi`, `Yvdot`, `Xudot` [kg]; `Nr`,
// `Yrdot`, `Nvdot` [kg m]; `Nrdot` [kg m^2]; with k = 0, `Nr_U0` [N m s] and `Kphi_U0`
// [N m/rad]; a basis function dU adds [s/m] (`Yv[dU]` [kg s/m^2]).
//
// Acceleration terms are linear in exactly one acceleration; together they form the
// hydrodynamic mass matrix M_A(i, j) = -dF_i/d(nu_dot_j), which for planing hulls is not
// symmetric and depends on speed and attitude through the condition polynomial.
//
// Added-mass bookkeeping: derivatives measured in captive tests at forward speed already
// contain the added-mass Coriolis and Munk effects, so the model adds nothing of its own.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "libsim/core/conventions.hpp"
#include "libsim/core/state.hpp"  // Vector6, Matrix6, the force channels (Channel)

namespace libsim {

/// Motion variables a monomial may contain, named by what they are (the symbols u, v, ...
/// name the state indices of core/state.hpp). The first six are in the order of nu, the next
/// six in the order of nu_dot (index - 6), so that a velocity's value is nu(index).
enum class MotionVariable {
  kSurgeVelocity, kSwayVelocity, kHeaveVelocity,  // u, v, w [m/s]
  kRollRate, kPitchRate, kYawRate,                 // p, q, r [rad/s]
  kSurgeAcceleration, kSwayAcceleration, kHeaveAcceleration,  // udot, vdot, wdot [m/s^2]
  kRollAcceleration, kPitchAcceleration, kYawAcceleration,     // pdot, qdot, rdot [rad/s^2]
  kSteeringAngle,                                  // delta [rad], rudder or nozzle angle
  kHeelAngle,                                      // phi [rad]
};

/// One factor x^power or |x|^power of a monomial.
struct MonomialFactor {
  MotionVariable variable = MotionVariable::kSwayVelocity;
  int power = 1;
  bool absolute = false;
  bool operator==(const MonomialFactor&) const = default;
};

/// A basis function of the condition dependence: dU^speed * dT^draught * dtheta^trim.
struct ConditionBasis {
  int speed = 0;
  int draught = 0;
  int trim = 0;
  /// "1", "dU", "dT*dtheta", "dU^2", ...
  std::string Name() const;
  /// Parses the form `Name` writes; throws InputError naming the text.
  static ConditionBasis Parse(const std::string& text);
  bool operator==(const ConditionBasis&) const = default;
};

/// The instantaneous condition the coefficients depend on.
struct HydroCondition {
  double draught = 0.0;  ///< T [m], at the centre of reference
  double trim = 0.0;     ///< theta [rad], positive bow up
  bool operator==(const HydroCondition&) const = default;
};

/// Which speed a model's speed powers U^k and the dU of its condition basis use
/// (DESIGN.md section 3: "U is the instantaneous total speed unless a file declares the
/// carriage speed").
enum class SpeedBasis {
  /// The instantaneous total speed U = |(u, v, w)| at the centre of reference.
  kTotal,
  /// The carriage speed of a captive test (HydroMotion::carriage_speed): the convention of a
  /// campaign whose forces were made prime with the constant towing speed of each run,
  /// F = 0.5 rho L^2 U_c^2 F'(v / U_c, r L / U_c, ...), so that e.g. `Yvvv` multiplies v^3 / U_c.
  /// A free-running craft has no carriage: there (carriage_speed 0) the total speed stands in
  /// for it, the speed of the craft along its own path, which is what the towing speed is
  /// along the mean path of a captive run. The two agree in straight running and differ by
  /// O(v'^2) in the oscillation of a PMM run, which is where the fit must tell them apart.
  kCarriage,
};

/// The reference condition of a model's condition polynomials.
struct ReferenceCondition {
  double speed = 1.0;    ///< U_ref [m/s]
  double draught = 0.0;  ///< T_ref [m]
  double trim = 0.0;     ///< theta_ref [rad]
  /// When true, the variable u in the monomials stands for the surge perturbation u - U_ref
  /// (the convention of the Mariner PMM derivatives, Chislett and Strom-Tejsen 1965); the
  /// total speed U that the prime scaling uses is unaffected.
  bool surge_is_perturbation = false;
  /// The speed of the speed powers and of dU (SpeedBasis).
  SpeedBasis speed_basis = SpeedBasis::kTotal;
  bool operator==(const ReferenceCondition&) const = default;
};

/// The motion a model is evaluated at, at the centre of reference in body axes.
struct HydroMotion {
  /// Body velocities nu = (u, v, w [m/s], p, q, r [rad/s]).
  Vector6 nu = Vector6::Zero();
  /// Body accelerations nu_dot = (udot, vdot, wdot [m/s^2], pdot, qdot, rdot [rad/s^2]).
  Vector6 nu_dot = Vector6::Zero();
  /// Steering angle delta of the rudder or nozzle [rad], > 0 turns the craft to starboard.
  double delta = 0.0;
  /// Heel phi [rad], > 0 starboard down.
  double phi = 0.0;
  /// Carriage speed U_c [m/s] of a captive test; 0 in free running. Used only by a model
  /// whose ReferenceCondition::speed_basis is SpeedBasis::kCarriage.
  double carriage_speed = 0.0;
  /// Total speed U = |(u, v, w)| [m/s], the speed the prime scaling refers to by default.
  double Speed() const;
};

/// Where a coefficient's value came from.
enum class TermOrigin { kFitted, kEstimated, kPublished };

/// One term of the model.
struct HydroTerm {
  std::string name;
  Channel channel = kForceY;
  std::vector<MonomialFactor> monomial;
  int speed_power = 0;
  std::vector<ConditionBasis> basis;   ///< at least one; usually "1" first
  /// One per basis function, SI: the channel's unit [N or N m] over the units of U^k, of the
  /// monomial and of the basis function (the file comment gives the rule and examples).
  std::vector<double> coefficients;
  std::vector<double> standard_errors; ///< empty or one per basis function, the coefficients' units
  TermOrigin origin = TermOrigin::kPublished;
  std::string source;                  ///< citation or rationale
  bool operator==(const HydroTerm&) const = default;

  /// Index 0..5 of the acceleration this term multiplies, or -1 for a force term.
  int AccelerationIndex() const;

  /// Builds a term from its name with the default (prime) speed power and the basis "1".
  /// A suffix `_U<k>` on the name sets speed power k instead (`Z0_U0`: a zero-motion force
  /// independent of speed, such as buoyancy; `Kphi_U0`: hydrostatic heel stiffness), so one
  /// monomial may appear with two speed powers. Throws InputError for a name that does not parse.
  static HydroTerm FromName(const std::string& name, double value);
};

/// Parses a coefficient name into its channel and monomial; returns false when the name
/// does not follow the convention. Repeated variables are merged (`Yvvr` = v^2 r).
bool ParseTermName(const std::string& name, Channel* channel, std::vector<MonomialFactor>* monomial,
                   std::string* error);

/// Default prime-scaling speed power of a monomial (see the file comment).
int PrimeSpeedPower(const std::vector<MonomialFactor>& monomial);

/// True when two terms multiply the same regressor: the same channel, speed power and
/// monomial, whatever the order their names list the variables in (`Xrv` and `Xvr`, `Yvvr`
/// and `Yvrv`). A model holding both could not tell their coefficients apart.
bool SameRegressor(const HydroTerm& a, const HydroTerm& b);

/// The term-list model.
class HydroModel {
 public:
  HydroModel() = default;
  HydroModel(ReferenceCondition reference, std::vector<HydroTerm> terms);

  const ReferenceCondition& reference() const { return reference_; }
  const std::vector<HydroTerm>& terms() const { return terms_; }
  /// Finds a term by name; nullptr when absent.
  const HydroTerm* Find(const std::string& name) const;

  /// Number of coefficients c_b over all terms (the fitter's parameter vector).
  int ParameterCount() const { return parameter_count_; }
  /// Parameter names: the term name, with "[basis]" appended for a basis other than "1".
  std::vector<std::string> ParameterNames() const;
  /// The coefficients in parameter order, and setting them back.
  Eigen::VectorXd Parameters() const;
  void SetParameters(const Eigen::VectorXd& parameters);

  /// Forces and moments [N, N m] of the force terms (no acceleration terms) at the COR.
  Vector6 Forces(const HydroMotion& motion, const HydroCondition& condition) const;
  /// Forces() and AddedMass() in one pass over the terms (the same numbers, bit for bit).
  void Evaluate(const HydroMotion& motion, const HydroCondition& condition, Vector6* forces,
                Matrix6* added_mass) const;
  /// Forces of all terms, acceleration terms included (what a captive test measures).
  Vector6 TotalForces(const HydroMotion& motion, const HydroCondition& condition) const;
  /// The hydrodynamic mass matrix M_A(i, j) = -dF_i/d(nu_dot_j) [kg, kg m, kg m^2].
  Matrix6 AddedMass(const HydroMotion& motion, const HydroCondition& condition) const;
  /// Regression matrix R (6 x ParameterCount) with TotalForces = R * Parameters().
  Eigen::Matrix<double, 6, Eigen::Dynamic> Regressors(const HydroMotion& motion,
                                                     const HydroCondition& condition) const;
  bool operator==(const HydroModel&) const = default;

 private:
  // Value of U^k m(motion) phi-independent part of term t, optionally skipping its
  // acceleration factor.
  double MotionFactor(const HydroTerm& term, const HydroMotion& motion, double speed,
                      bool skip_acceleration) const;
  double BasisValue(const ConditionBasis& basis, double speed,
                    const HydroCondition& condition) const;

  ReferenceCondition reference_;
  std::vector<HydroTerm> terms_;
  int parameter_count_ = 0;
};

/// A term list prepared for repeated evaluation (the right-hand side of a simulation): the
/// terms' structure (channel, acceleration column, speed power, the velocity, rudder and heel
/// factors, whether the condition basis is the constant "1") is read once from the model;
/// the coefficients are read from the model at each evaluation, so SetParameters on the model
/// is seen. Evaluate gives HydroModel::Evaluate's numbers bit for bit (the same products in the
/// same order, each channel summed in the model's term order); it only avoids re-deriving the
/// structure per term: each power a term needs (U^k, v^2, |r|^3, ...) is computed once per
/// evaluation, however many terms share it. Refers to the model: the model must outlive it and
/// keep its terms (not its values).
class TermListEvaluator {
 public:
  explicit TermListEvaluator(const HydroModel& model);
  /// Forces [N, N m] of the force terms and the mass matrix M_A [kg, kg m, kg m^2] of the
  /// acceleration terms at the COR, as HydroModel::Evaluate; *added_mass must be zero on
  /// entry (ForceModule::Evaluate's contract), the terms are subtracted from it.
  void Evaluate(const HydroMotion& motion, const HydroCondition& condition, Vector6* forces,
                Matrix6* added_mass) const;
  /// The columns of M_A that can change with the motion or the condition, bit j for column
  /// j: those with an acceleration term whose speed power is not 0, whose basis is not the
  /// constant "1", or whose monomial has a factor besides its acceleration. Every other column
  /// is the same at every evaluation while the coefficients stay as they are.
  unsigned VaryingMassColumns() const;

 private:
  // One power evaluated per call: the speed's (variable -1) or a motion variable's (index
  // into the motion values: u..r 0-5, delta 12, phi 13), of its value or its magnitude.
  struct Power {
    int variable = -1;
    int power = 0;
    bool absolute = false;
    bool operator==(const Power&) const = default;
  };
  struct Term {
    const HydroTerm* term = nullptr;
    int channel = 0;
    int acceleration = -1;   // column of M_A, or -1 for a force term
    int speed_power = 0;     // powers_[speed_power_slot] is U^speed_power
    int speed_power_slot = 0;
    int first_factor = 0;    // slots of its non-acceleration factors, in the monomial's order:
    int factor_count = 0;    // factor_slots_[first, first + count)
    bool constant_basis = false;  // the one basis function "1"
  };
  int SlotOf(const Power& power);

  const HydroModel* model_;
  // Force terms by channel (X first), each channel in the model's order, then the
  // acceleration terms in the model's order.
  std::vector<Term> terms_;
  struct ChannelRange {
    int channel = 0;
    int end = 0;  // the channel's force terms end at terms_[end]
  };
  std::vector<ChannelRange> channels_;  // the channels that have force terms
  int force_terms_ = 0;
  std::vector<int> factor_slots_;
  std::vector<Power> powers_;
};

/// Factor that turns a non-dimensional coefficient of `term` in `basis` (prime or MMG L*d)
/// into the dimensional SI coefficient of the term with its prime speed power: force scale
/// 0.5 rho L A (times L for a moment channel) times L for each p q r and udot vdot wdot
/// factor and L^2 for each pdot qdot rdot factor; u v w, delta and phi are dimensionless
/// through U. The basis speed is irrelevant (the U dependence stays in the term). Throws
/// InputError if the term's speed power is not the prime one.
double DimensionalFactor(const HydroTerm& term, const NonDimensionalBasis& basis);

/// Channel letter ('X'...'N') and its index.
char ChannelLetter(Channel channel);

}  // namespace libsim
