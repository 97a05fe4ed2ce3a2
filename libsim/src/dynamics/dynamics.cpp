#include "libsim/dynamics/dynamics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "libsim/core/conventions.hpp"
#include "libsim/core/errors.hpp"

namespace libsim {
namespace {

using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;

// `block` (over the active dofs `active`, in order) written into the rows and columns of a
// 6 x 6 matrix that is zero elsewhere.
Matrix6 EmbedActive(const SmallMatrix& block, const std::vector<int>& active) {
  Matrix6 out = Matrix6::Zero();
  for (std::size_t i = 0; i < active.size(); ++i) {
    for (std::size_t j = 0; j < active.size(); ++j) {
      out(active[i], active[j]) = block(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
  return out;
}

}  // namespace

Vector6 ForceBreakdown::Total() const {
  Vector6 total = Vector6::Zero();
  for (const auto& f : modules) total += f;
  return total;
}

std::vector<std::string> ForceColumnNames(const Vessel& vessel) {
  static const char* const kChannels[] = {"X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm"};
  std::vector<std::string> columns;
  for (const std::string& m : vessel.forces.Names()) {
    for (const char* c : kChannels) columns.push_back(std::string(c).insert(1, "_" + m));
  }
  return columns;
}

const Vector6& ForceBreakdown::Of(const Vessel& vessel, std::string_view module) const {
  const int i = vessel.forces.IndexOf(module);
  if (i < 0) throw std::out_of_range("force breakdown: vessel '" + vessel.name + "' has no force module '" + std::string(module) + "'");
  return modules.at(static_cast<std::size_t>(i));
}

Vector6 CaptiveForces::Total() const {
  Vector6 total = Vector6::Zero();
  for (const auto& f : modules) total += f;
  return total;
}

Vector6 CaptiveForces::WithoutPropulsion() const {
  Vector6 total = Vector6::Zero();
  for (std::size_t i = 0; i < modules.size(); ++i) {
    if (!propulsion[i]) total += modules[i];
  }
  return total;
}

// ---------------------------------------------------------------------------------------
// Binding the modules.

class Dynamics::Binder : public BindContext {
 public:
  struct PublishedValue {
    std::size_t module = 0;
    std::string quantity;
  };

  Binder(Dynamics& dynamics) : d_(dynamics) {}

  void Start(std::size_t index) {
    index_ = index;
    declared_added_mass_ = false;
    declared_propulsion_ = false;
  }
  bool declared_added_mass() const { return declared_added_mass_; }
  bool declared_propulsion() const { return declared_propulsion_; }
  const std::vector<PublishedValue>& published() const { return published_; }

  const Vessel& vessel() const override { return d_.vessel_; }
  std::size_t module_index() const override { return index_; }
  std::vector<const ForceModule*> EarlierModules() const override {
    std::vector<const ForceModule*> out;
    for (std::size_t i = 0; i < index_; ++i) out.push_back(&d_.vessel_.forces[i]);
    return out;
  }
  int SteeringControl() override { return kSteeringControl; }
  int AddControl(const std::string& quantity, ControlKind kind, double value, double scale_per_speed) override {
    const int slot = static_cast<int>(d_.control_info_.size());
    d_.control_info_.push_back({Name() + "." + quantity, kind, value, scale_per_speed});
    d_.controls_.push_back(value);
    if (kind == ControlKind::kRate) {
      if (value == 0.0) d_.free_rates_.push_back(d_.rate_controls_.size());
      d_.rate_controls_.push_back(slot);
      declared_propulsion_ = true;
    } else if (kind == ControlKind::kThrust) {
      if (value == 0.0) d_.free_thrusts_.push_back(d_.thrust_controls_.size());
      d_.thrust_controls_.push_back(slot);
      declared_propulsion_ = true;
    }
    return slot;
  }
  int Publish(const std::string& quantity, double initial) override {
    published_.push_back({index_, quantity});
    d_.published_.push_back(initial);
    return static_cast<int>(d_.published_.size()) - 1;
  }
  int Published(const std::string& module, const std::string& quantity) const override {
    const int m = d_.vessel_.forces.IndexOf(module);
    if (m < 0 || static_cast<std::size_t>(m) >= index_) {
      throw InputError("force module '" + Name() + "': expected an earlier module named '" + module +
                       "' (modules read only what the modules before them publish), got " +
                       (m < 0 ? std::string("no such module") : "module '" + module + "' after it"));
    }
    for (std::size_t k = 0; k < published_.size(); ++k) {
      if (published_[k].module == static_cast<std::size_t>(m) && published_[k].quantity == quantity) {
        return static_cast<int>(k);
      }
    }
    throw InputError("force module '" + Name() + "': expected module '" + module + "' to publish '" + quantity +
                     "', got a module of model '" + std::string(d_.vessel_.forces[static_cast<std::size_t>(m)].model()) +
                     "', which does not");
  }
  double SumPublished(const std::string& quantity) const override {
    double sum = 0.0;
    for (std::size_t k = 0; k < published_.size(); ++k) {
      if (published_[k].module < index_ && published_[k].quantity == quantity) sum += d_.published_[k];
    }
    return sum;
  }
  void DeclareAddedMass(unsigned varying_columns) override {
    declared_added_mass_ = true;
    varying_columns_ |= varying_columns & kAllMassColumns;
  }
  // The union over the modules bound so far.
  unsigned varying_columns() const { return varying_columns_; }

 private:
  std::string Name() const { return d_.vessel_.forces[index_].name(); }

  Dynamics& d_;
  std::size_t index_ = 0;
  bool declared_added_mass_ = false;
  bool declared_propulsion_ = false;
  unsigned varying_columns_ = 0;
  std::vector<PublishedValue> published_;
};

Dynamics::Dynamics(const Vessel& vessel) : vessel_(vessel), rigid_body_coriolis_(vessel.mass) {
  rigid_body_mass_ = RigidBodyMassMatrix(vessel.mass);
  environment_.rho = vessel.particulars.rho;
  for (int i = 0; i < 6; ++i) {
    if (vessel.active_dofs[i]) active_.push_back(i);
  }
  control_info_.push_back({"steering", ControlKind::kSteeringAngle, 0.0, 0.0});
  controls_.push_back(0.0);
  Binder binder(*this);
  bool trim_known = false;
  for (std::size_t i = 0; i < vessel.forces.size(); ++i) {
    const ForceModule& module = vessel.forces[i];
    binder.Start(i);
    Bound bound;
    bound.module = &module;
    bound.workspace = module.Bind(binder);
    bound.added_mass = binder.declared_added_mass();
    bound.captive = module.ActsInCaptiveMode();
    bound.propulsion = binder.declared_propulsion();
    modules_.push_back(std::move(bound));
    if (!trim_known) {
      if (const auto trim = module.DesignTrim(vessel)) {
        design_trim_ = *trim;
        trim_known = true;
      }
    }
  }
  for (int j : active_) {
    if ((binder.varying_columns() >> j) & 1u) {
      varying_.push_back(j);
      varying_columns_ |= 1u << j;
    } else {
      constant_.push_back(j);
    }
  }
  // A rank-one or rank-two update costs a fraction of a 6 x 6 LU; beyond two columns the
  // savings shrink and the capacitance matrix would need a factorization of its own.
  constexpr std::size_t kMaxLowRankColumns = 2;
  mass_solve_ = varying_.empty()                          ? MassSolve::kConstant
                : varying_.size() <= kMaxLowRankColumns ? MassSolve::kLowRankUpdate
                                                        : MassSolve::kFactorizeEachCall;
  for (std::size_t k = 0; k < binder.published().size(); ++k) {
    const std::string& q = binder.published()[k].quantity;
    if (q == "stiffness_heave") stiffness_(0) += published_[k];
    if (q == "stiffness_roll") stiffness_(1) += published_[k];
    if (q == "stiffness_pitch") stiffness_(2) += published_[k];
  }
  for (int slot : rate_controls_) propulsion_.propeller_rates.push_back(controls_[static_cast<std::size_t>(slot)]);
  for (int slot : thrust_controls_) propulsion_.waterjet_thrusts.push_back(controls_[static_cast<std::size_t>(slot)]);
  propulsion_.approach_speed = vessel.particulars.service_speed;
  SetPropulsion(propulsion_);
}

Dynamics::~Dynamics() = default;

void Dynamics::ApplyControls(const PropulsionSetPoint& set_point) const {
  for (std::size_t i = 0; i < rate_controls_.size() && i < set_point.propeller_rates.size(); ++i) {
    controls_[static_cast<std::size_t>(rate_controls_[i])] = set_point.propeller_rates[i];
  }
  for (std::size_t i = 0; i < thrust_controls_.size() && i < set_point.waterjet_thrusts.size(); ++i) {
    controls_[static_cast<std::size_t>(thrust_controls_[i])] = set_point.waterjet_thrusts[i];
  }
}

void Dynamics::SetPropulsion(const PropulsionSetPoint& set_point) {
  propulsion_ = set_point;
  ApplyControls(set_point);
  OperatingPoint point;
  point.approach_speed = set_point.approach_speed;
  point.mass_matrix = MassMatrix(StraightRunningState(std::max(set_point.approach_speed, 0.0)), 0.0);
  if (mass_solve_ == MassSolve::kLowRankUpdate) SetMassReference(point.mass_matrix);
  for (Bound& b : modules_) {
    b.module->SetOperatingPoint(point, b.workspace.get());
    b.vanishes = !b.added_mass && b.module->Vanishes(b.workspace.get());
  }
}

Vector12 Dynamics::StraightRunningState(double speed) const {
  Vector12 x = Vector12::Zero();
  x(kTheta) = vessel_.active_dofs[kPitch] ? design_trim_ : 0.0;
  x(kU) = speed;
  return x;
}

HydroCondition Dynamics::ConditionOf(const Vector12& state) const {
  return {vessel_.particulars.draught + state(kZ), state(kTheta)};
}

// ---------------------------------------------------------------------------------------
// Evaluation.

void Dynamics::EvaluateModules(const BodyKinematics& kinematics, double delta, const HydroCondition& condition,
                               const Vector6* imposed, Vector6* total, Matrix6* added_mass,
                               std::vector<Vector6>* per_module) const {
  controls_[kSteeringControl] = delta;
  added_mass->setZero();
  total->setZero();
  ForceContext context;
  context.t = time_;
  context.kinematics = &kinematics;
  context.condition = condition;
  context.controls = controls_.data();
  context.approach_speed = propulsion_.approach_speed;
  context.environment = &environment_;
  context.published = published_.data();
  context.added_mass = added_mass;
  context.imposed_accelerations = imposed;
  context.carriage_speed = carriage_speed_;
  context.steering_cache = &steering_cache_;
  if (per_module != nullptr) per_module->assign(modules_.size(), Vector6::Zero());
  bool any_added_mass = false;
  for (std::size_t i = 0; i < modules_.size(); ++i) {
    const Bound& b = modules_[i];
    if (imposed != nullptr && !b.captive) continue;
    // A module that adds exactly +-0 changes no sum; the breakdown still shows it.
    if (b.vanishes && per_module == nullptr) continue;
    Vector6 force;
    if (b.added_mass && !any_added_mass) {
      // The first module with acceleration terms writes the (still zero) sum directly:
      // 0 + a is a.
      b.module->Evaluate(context, b.workspace.get(), &force, added_mass);
      any_added_mass = true;
      if (imposed != nullptr) force -= *added_mass * *imposed;
    } else if (b.added_mass) {
      Matrix6 a = Matrix6::Zero();
      b.module->Evaluate(context, b.workspace.get(), &force, &a);
      // A later module sees the acceleration terms of the earlier ones (context.added_mass).
      *added_mass += a;
      if (imposed != nullptr) force -= a * *imposed;
    } else {
      b.module->Evaluate(context, b.workspace.get(), &force, nullptr);
    }
    *total += force;
    if (per_module != nullptr) (*per_module)[i] = force;
  }
}

ForceBreakdown Dynamics::Forces(const Vector12& state, double delta) const {
  ForceBreakdown out;
  Vector6 total;
  Matrix6 added;
  EvaluateModules(BodyKinematics(state), delta, ConditionOf(state), nullptr, &total, &added, &out.modules);
  return out;
}

ForceBreakdown Dynamics::Forces(double t, const Vector12& state, double delta) const {
  time_ = t;
  ForceBreakdown out = Forces(state, delta);
  time_ = 0.0;
  return out;
}

Vector6 Dynamics::Accelerations(double t, const Vector12& state, double delta, ForceBreakdown* breakdown) const {
  time_ = t;
  const Vector6 a = Accelerations(state, delta, breakdown);
  time_ = 0.0;
  return a;
}

Vector12 Dynamics::Derivative(double t, const Vector12& state, double delta, ForceBreakdown* breakdown) const {
  time_ = t;
  const Vector12 dx = Derivative(state, delta, breakdown);
  time_ = 0.0;
  return dx;
}

Matrix6 Dynamics::MassMatrix(const Vector12& state, double delta) const {
  Vector6 total;
  Matrix6 added;
  EvaluateModules(BodyKinematics(state), delta, ConditionOf(state), nullptr, &total, &added, nullptr);
  return rigid_body_mass_ + added;
}

CaptiveForces Dynamics::Captive(const CaptiveState& imposed) const {
  Vector12 x = Vector12::Zero();
  x(kZ) = imposed.condition.draught - vessel_.particulars.draught;
  x(kPhi) = imposed.phi;
  x(kTheta) = imposed.condition.trim;
  x.segment<6>(kNu) = imposed.nu;
  carriage_speed_ = imposed.carriage_speed;
  CaptiveForces out;
  Vector6 total;
  Matrix6 added;
  EvaluateModules(BodyKinematics(x), imposed.delta, imposed.condition, &imposed.nu_dot, &total, &added, &out.modules);
  carriage_speed_ = 0.0;
  for (const Bound& b : modules_) out.propulsion.push_back(b.propulsion);
  return out;
}

void Dynamics::SetMassReference(const Matrix6& mass) const {
  reference_mass_ = mass;
  const auto n = static_cast<Eigen::Index>(active_.size());
  SmallMatrix block(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) block(i, j) = mass(active_[static_cast<std::size_t>(i)], active_[static_cast<std::size_t>(j)]);
  }
  const SmallMatrix inverse = Eigen::PartialPivLU<SmallMatrix>(block).inverse();
  reference_inverse_ = EmbedActive(inverse, active_);
  // The 1-norm condition number of M0: every low-rank solve starts with M0^-1 b, so a nearly
  // singular reference would spoil them all; such a vessel keeps the LU.
  constexpr double kMaxReferenceCondition = 1e10;
  const double condition = block.cwiseAbs().colwise().sum().maxCoeff() * inverse.cwiseAbs().colwise().sum().maxCoeff();
  reference_usable_ = condition <= kMaxReferenceCondition;  // false for NaN
}

bool Dynamics::SolveLowRank(const Matrix6& mass, const Vector6& rhs, Vector6* nu_dot) const {
  // The columns declared constant must be the reference's; a parameter set after bind (a
  // fit, a sweep) changes them, and the matrix at hand becomes the new reference.
  for (int j : constant_) {
    if (mass.col(j) != reference_mass_.col(j)) {
      SetMassReference(mass);
      break;
    }
  }
  if (!reference_usable_) return false;
  // A fixed dof's right-hand side must not reach the products (0 * inf would be NaN); the
  // reference inverse is zero in its rows and columns, so its acceleration comes out 0.
  Vector6 b = rhs;
  for (int i = 0; i < 6; ++i) {
    if (!vessel_.active_dofs[static_cast<std::size_t>(i)]) b(i) = 0.0;
  }
  // M = M0 + E with E = e P_S^T, e the change of the varying columns (active rows only):
  // M^-1 b = y - z C^-1 y_S with y = M0^-1 b, z = M0^-1 e and C = I + z_S (rows S of z).
  // The correction divides by C; when C is far from I relative to z_S, y and the correction
  // nearly cancel and digits are lost, so the LU takes over. kMaxAmplification bounds
  // ||C^-1|| (1 + ||z_S||) (1-norms), which is 1 when E = 0.
  constexpr double kMaxAmplification = 1e4;
  const Vector6 y = reference_inverse_ * b;
  Vector6 x;
  if (varying_.size() == 1) {
    const int s = varying_[0];
    Vector6 e = mass.col(s) - reference_mass_.col(s);
    for (int i = 0; i < 6; ++i) {
      if (!vessel_.active_dofs[static_cast<std::size_t>(i)]) e(i) = 0.0;
    }
    const Vector6 z = reference_inverse_ * e;
    const double c = 1.0 + z(s);
    if (!(std::abs(c) * kMaxAmplification >= 1.0 + std::abs(z(s)))) return false;  // false for NaN too
    x = y - z * (y(s) / c);
  } else {
    const int s0 = varying_[0];
    const int s1 = varying_[1];
    Eigen::Matrix<double, 6, 2> e;
    e.col(0) = mass.col(s0) - reference_mass_.col(s0);
    e.col(1) = mass.col(s1) - reference_mass_.col(s1);
    for (int i = 0; i < 6; ++i) {
      if (!vessel_.active_dofs[static_cast<std::size_t>(i)]) e.row(i).setZero();
    }
    const Eigen::Matrix<double, 6, 2> z = reference_inverse_ * e;
    Eigen::Matrix2d z_s;
    z_s << z(s0, 0), z(s0, 1), z(s1, 0), z(s1, 1);
    const Eigen::Matrix2d c = Eigen::Matrix2d::Identity() + z_s;
    const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
    Eigen::Matrix2d c_inverse;
    c_inverse << c(1, 1), -c(0, 1), -c(1, 0), c(0, 0);
    c_inverse /= det;
    const double amplification =
        c_inverse.cwiseAbs().colwise().sum().maxCoeff() * (1.0 + z_s.cwiseAbs().colwise().sum().maxCoeff());
    if (!(amplification <= kMaxAmplification)) return false;
    x = y - z * (c_inverse * Eigen::Vector2d(y(s0), y(s1)));
  }
  for (int i = 0; i < 6; ++i) {
    if (!vessel_.active_dofs[static_cast<std::size_t>(i)]) x(i) = 0.0;
  }
  *nu_dot = x;
  return true;
}

Vector6 Dynamics::Solve(const Matrix6& mass, const Vector6& rhs) const {
  if (mass_solve_ == MassSolve::kLowRankUpdate) {
    Vector6 nu_dot;
    if (SolveLowRank(mass, rhs, &nu_dot)) return nu_dot;
  }
  const bool same = factorized_ && mass == factorized_mass_;
  if (same) {
    // A mass matrix solved twice in a row (one that does not depend on the state, as
    // KVLCC2's) is likely solved again at every step: its inverse makes each solve one
    // fixed-size product instead of two triangular solves.
    if (!inverse_known_) {
      inverse_ = active_.size() == 6 ? Matrix6(lu6_.inverse()) : EmbedActive(lu_active_.inverse(), active_);
      inverse_known_ = true;
    }
    Vector6 nu_dot = inverse_ * rhs;
    // Exactly 0 for a fixed dof, whatever its right-hand side (0 * inf would be NaN).
    if (active_.size() < 6) {
      for (int i = 0; i < 6; ++i) {
        if (!vessel_.active_dofs[static_cast<std::size_t>(i)]) nu_dot(i) = 0.0;
      }
    }
    return nu_dot;
  }
  factorized_mass_ = mass;
  factorized_ = true;
  inverse_known_ = false;
  if (active_.size() == 6) {
    lu6_.compute(mass);
    return lu6_.solve(rhs);
  }
  // The active degrees of freedom only, in fixed-capacity storage (no allocation).
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  const auto n = static_cast<Eigen::Index>(active_.size());
  SmallMatrix m(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = mass(active_[static_cast<std::size_t>(i)], active_[static_cast<std::size_t>(j)]);
  }
  lu_active_.compute(m);
  SmallVector r(n);
  for (Eigen::Index i = 0; i < n; ++i) r(i) = rhs(active_[static_cast<std::size_t>(i)]);
  const SmallVector a = lu_active_.solve(r);
  Vector6 nu_dot = Vector6::Zero();
  for (Eigen::Index i = 0; i < n; ++i) nu_dot(active_[static_cast<std::size_t>(i)]) = a(i);
  return nu_dot;
}

Vector6 Dynamics::AccelerationsAt(const BodyKinematics& kinematics, double delta, ForceBreakdown* breakdown) const {
  const Vector12& state = kinematics.state();
  Vector6 total;
  Matrix6 added;
  EvaluateModules(kinematics, delta, ConditionOf(state), nullptr, &total, &added,
                  breakdown != nullptr ? &breakdown->modules : nullptr);
  const Vector6 nu = state.segment<6>(kNu);
  const Vector6 rhs = vessel_.rigid_body_coriolis_in_hull ? total : Vector6(total - rigid_body_coriolis_.Force(nu));
  return Solve(rigid_body_mass_ + added, rhs);
}

Vector6 Dynamics::Accelerations(const Vector12& state, double delta, ForceBreakdown* breakdown) const {
  return AccelerationsAt(BodyKinematics(state), delta, breakdown);
}

Vector12 Dynamics::Derivative(const Vector12& state, double delta, ForceBreakdown* breakdown) const {
  const BodyKinematics kinematics(state);
  Vector12 dx;
  dx.head<3>() = kinematics.rotation() * state.segment<3>(kU);
  dx.segment<3>(kPhi) = kinematics.EulerRate() * state.segment<3>(kP);
  dx.segment<6>(kNu) = AccelerationsAt(kinematics, delta, breakdown);
  for (int i = kZ; i <= kPsi; ++i) {
    if (!vessel_.active_dofs[static_cast<std::size_t>(i)]) dx(i) = 0.0;
  }
  return dx;
}

// ---------------------------------------------------------------------------------------
// Propulsion for an approach speed.

PropulsionSetPoint Dynamics::PropulsionForApproachSpeed(double approach_speed) const {
  return PropulsionForApproachSpeed(approach_speed, StraightRunningState(approach_speed));
}

PropulsionSetPoint Dynamics::PropulsionForApproachSpeed(double approach_speed, const Vector12& attitude) const {
  if (!(approach_speed > 0.0)) {
    throw InputError("approach speed: expected a positive speed, got " + std::to_string(approach_speed) + " m/s");
  }
  PropulsionSetPoint set = propulsion_;
  set.approach_speed = approach_speed;
  // A second workspace, so that this one's set point and operating point stay as they are.
  Dynamics trial(vessel_);
  // The attitude given (sinkage, trim), running straight at the approach speed along the
  // earth horizontal: body (u, w) = U (cos theta, sin theta).
  Vector12 x = Vector12::Zero();
  x(kZ) = attitude(kZ);
  x(kTheta) = attitude(kTheta);
  x(kU) = approach_speed * std::cos(attitude(kTheta));
  x(kW) = approach_speed * std::sin(attitude(kTheta));
  if (!vessel_.active_dofs[kHeave] && !vessel_.active_dofs[kPitch]) x = StraightRunningState(approach_speed);
  auto surge_force = [&](const PropulsionSetPoint& s) {
    trial.ApplyControls(s);
    trial.propulsion_.approach_speed = s.approach_speed;
    Vector6 total;
    Matrix6 added;
    trial.EvaluateModules(BodyKinematics(x), 0.0, trial.ConditionOf(x), nullptr, &total, &added, nullptr);
    return total(kForceX);
  };
  if (!free_thrusts_.empty()) {
    // Thrust enters linearly: the surge force without it and with a trial thrust of the
    // order of the resistance give the thrust that balances it.
    for (auto i : free_thrusts_) set.waterjet_thrusts[i] = 0.0;
    const double residual = surge_force(set);
    const double trial_thrust = std::max(std::abs(residual), 1.0);
    PropulsionSetPoint with = set;
    for (auto i : free_thrusts_) with.waterjet_thrusts[i] = trial_thrust;
    const double per_newton = (surge_force(with) - residual) / trial_thrust;
    for (auto i : free_thrusts_) set.waterjet_thrusts[i] = -residual / per_newton;
  }
  if (!free_rates_.empty()) {
    auto with_rate = [&](double n) {
      PropulsionSetPoint s = set;
      for (auto i : free_rates_) s.propeller_rates[i] = n;
      return surge_force(s);
    };
    double low = 0.0;
    // Propeller rates from the surge speed: start near n = u/D and widen until thrust wins.
    const ControlInfo& first = control_info_[static_cast<std::size_t>(rate_controls_[free_rates_.front()])];
    double high = approach_speed * first.scale_per_speed;
    int widen = 0;
    while (with_rate(high) < 0.0) {
      high *= 2.0;
      if (++widen > 40) {
        throw NumericalError("propulsion: no propeller rate up to " + std::to_string(high) +
                             " rev/s balances the resistance at " + std::to_string(approach_speed) +
                             " m/s; check K_T, wake and the resistance terms");
      }
    }
    for (int it = 0; it < 200 && high - low > 1e-12 * high; ++it) {
      const double mid = 0.5 * (low + high);
      (with_rate(mid) < 0.0 ? low : high) = mid;
    }
    for (auto i : free_rates_) set.propeller_rates[i] = 0.5 * (low + high);
  }
  return set;
}

}  // namespace libsim
