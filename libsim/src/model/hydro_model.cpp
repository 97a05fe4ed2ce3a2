#include "libsim/model/hydro_model.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>
#include <cmath>
#include <map>

#include "libsim/core/errors.hpp"

namespace libsim {
namespace {

inline double IntegerPower(double x, int n) {
  // The usual powers directly, with the products of the loop below (bit for bit the same).
  switch (n) {
    case 0: return 1.0;
    case 1: return x;
    case 2: return x * x;
    case 3: return x * x * x;
    default: break;
  }
  double result = 1.0;
  const bool invert = n < 0;
  for (int i = 0; i < std::abs(n); ++i) result *= x;
  return invert ? 1.0 / result : result;
}

bool IsAcceleration(MotionVariable v) {
  return v >= MotionVariable::kSurgeAcceleration && v <= MotionVariable::kYawAcceleration;
}
bool IsVelocity(MotionVariable v) { return v <= MotionVariable::kYawRate; }

double VariableValue(MotionVariable v, const HydroMotion& m, const ReferenceCondition& reference) {
  const int i = static_cast<int>(v);
  if (i == kSurge && reference.surge_is_perturbation) return m.nu(kSurge) - reference.speed;
  if (i < 6) return m.nu(i);
  if (i < 12) return m.nu_dot(i - 6);
  return v == MotionVariable::kSteeringAngle ? m.delta : m.phi;
}

}  // namespace

double HydroMotion::Speed() const { return nu.head<3>().norm(); }

char ChannelLetter(Channel channel) { return "XYZKMN"[static_cast<int>(channel)]; }

std::string ConditionBasis::Name() const {
  std::string name;
  auto add = [&name](const char* symbol, int power) {
    if (power == 0) return;
    if (!name.empty()) name += "*";
    name += symbol;
    if (power != 1) name += "^" + std::to_string(power);
  };
  add("dU", speed);
  add("dT", draught);
  add("dtheta", trim);
  return name.empty() ? "1" : name;
}

ConditionBasis ConditionBasis::Parse(const std::string& text) {
  ConditionBasis basis;
  if (text == "1") return basis;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('*', start), text.size());
    const std::string factor = text.substr(start, end - start);
    const std::size_t caret = factor.find('^');
    const std::string symbol = factor.substr(0, caret);
    int power = 1;
    if (caret != std::string::npos) {
      const std::string digits = factor.substr(caret + 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
          digits.size() > 2) {
        throw InputError("condition basis '" + text + "': expected a power 1..99 after '^', got '" +
                         digits + "'");
      }
      power = std::stoi(digits);
    }
    int* slot = symbol == "dU" ? &basis.speed : symbol == "dT" ? &basis.draught
                : symbol == "dtheta" ? &basis.trim : nullptr;
    if (slot == nullptr || power < 1) {
      throw InputError("condition basis '" + text +
                       "': expected '1' or a product of dU, dT, dtheta with optional ^n, got '" +
                       factor + "'");
    }
    *slot += power;
    start = end + 1;
  }
  return basis;
}

bool ParseTermName(const std::string& name, Channel* channel,
                   std::vector<MonomialFactor>* monomial, std::string* error) {
  static const std::string kLetters = "XYZKMN";
  if (name.size() < 2 || kLetters.find(name[0]) == std::string::npos) {
    *error = "a name that starts with a force letter X Y Z K M N followed by motion variables";
    return false;
  }
  *channel = static_cast<Channel>(kLetters.find(name[0]));
  monomial->clear();
  std::size_t i = 1;
  if (name.substr(1) == "0") return true;
  // Longest tokens first so that "phi" is not read as p, "delta" not as d.
  static const std::vector<std::pair<std::string, MotionVariable>> kTokens = {
      {"delta", MotionVariable::kSteeringAngle},    {"phi", MotionVariable::kHeelAngle},
      {"udot", MotionVariable::kSurgeAcceleration}, {"vdot", MotionVariable::kSwayAcceleration},
      {"wdot", MotionVariable::kHeaveAcceleration}, {"pdot", MotionVariable::kRollAcceleration},
      {"qdot", MotionVariable::kPitchAcceleration}, {"rdot", MotionVariable::kYawAcceleration},
      {"u", MotionVariable::kSurgeVelocity},        {"v", MotionVariable::kSwayVelocity},
      {"w", MotionVariable::kHeaveVelocity},        {"p", MotionVariable::kRollRate},
      {"q", MotionVariable::kPitchRate},            {"r", MotionVariable::kYawRate}};
  while (i < name.size()) {
    bool absolute = false;
    if (name[i] == 'a') {
      absolute = true;
      ++i;
    }
    bool matched = false;
    for (const auto& entry : kTokens) {
      const std::string& token = entry.first;
      const MotionVariable variable = entry.second;
      if (name.compare(i, token.size(), token) == 0) {
        auto same = std::find_if(monomial->begin(), monomial->end(), [&](const MonomialFactor& f) {
          return f.variable == variable && f.absolute == absolute;
        });
        if (same != monomial->end()) {
          ++same->power;
        } else {
          monomial->push_back({variable, 1, absolute});
        }
        i += token.size();
        matched = true;
        break;
      }
    }
    if (!matched) {
      *error = "motion variables u v w p q r (with optional 'dot' or an 'a' prefix), delta, phi "
               "or 0 at position " + std::to_string(i + 1) + " of '" + name + "'";
      return false;
    }
  }
  int accelerations = 0;
  for (const auto& f : *monomial) {
    if (IsAcceleration(f.variable)) {
      accelerations += f.power;
      if (f.absolute) {
        *error = "an acceleration without an absolute value in '" + name + "'";
        return false;
      }
    }
  }
  if (accelerations > 1) {
    *error = "at most one acceleration factor (the model is linear in accelerations) in '" + name + "'";
    return false;
  }
  return true;
}

int PrimeSpeedPower(const std::vector<MonomialFactor>& monomial) {
  int power = 2;
  for (const auto& f : monomial) {
    if (IsVelocity(f.variable)) power -= f.power;
    if (IsAcceleration(f.variable)) power -= 2 * f.power;
  }
  return power;
}

bool SameRegressor(const HydroTerm& a, const HydroTerm& b) {
  if (a.channel != b.channel || a.speed_power != b.speed_power || a.monomial.size() != b.monomial.size()) return false;
  for (const auto& f : a.monomial) {
    const bool found = std::any_of(b.monomial.begin(), b.monomial.end(), [&](const MonomialFactor& g) {
      return g.variable == f.variable && g.power == f.power && g.absolute == f.absolute;
    });
    if (!found) return false;
  }
  return true;
}

int HydroTerm::AccelerationIndex() const {
  for (const auto& f : monomial) {
    if (IsAcceleration(f.variable)) return static_cast<int>(f.variable) - 6;
  }
  return -1;
}

HydroTerm HydroTerm::FromName(const std::string& name, double value) {
  HydroTerm term;
  std::string error;
  // An optional suffix _U<k> sets a speed power other than the prime one, so that one
  // monomial can carry two terms (Z0 for the dynamic lift, Z0_U0 for the buoyancy).
  std::string stem = name;
  std::optional<int> speed_power;
  if (const std::size_t at = name.rfind("_U"); at != std::string::npos) {
    const std::string digits = name.substr(at + 2);
    int k = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
      throw InputError("coefficient name '" + name + "': expected a speed power suffix _U<integer> such as _U0 or _U-1, got '_U" + digits + "'");
    }
    stem = name.substr(0, at);
    speed_power = k;
  }
  if (!ParseTermName(stem, &term.channel, &term.monomial, &error)) {
    throw InputError("coefficient name '" + name + "': expected " + error);
  }
  term.name = name;
  term.speed_power = speed_power.value_or(PrimeSpeedPower(term.monomial));
  term.basis = {ConditionBasis{}};
  term.coefficients = {value};
  return term;
}

HydroModel::HydroModel(ReferenceCondition reference, std::vector<HydroTerm> terms)
    : reference_(reference), terms_(std::move(terms)) {
  std::map<std::string, int> seen;
  for (const auto& t : terms_) {
    if (t.basis.empty() || t.basis.size() != t.coefficients.size()) {
      throw InputError("term " + t.name + ": expected one coefficient per condition basis function, got " +
                       std::to_string(t.coefficients.size()) + " coefficients for " +
                       std::to_string(t.basis.size()) + " basis functions");
    }
    if (!t.standard_errors.empty() && t.standard_errors.size() != t.coefficients.size()) {
      throw InputError("term " + t.name + ": expected one standard error per coefficient, got " +
                       std::to_string(t.standard_errors.size()));
    }
    if (seen[t.name]++ > 0) {
      throw InputError("term " + t.name + ": expected each term once, got it twice");
    }
    parameter_count_ += static_cast<int>(t.coefficients.size());
  }
}

const HydroTerm* HydroModel::Find(const std::string& name) const {
  for (const auto& t : terms_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

std::vector<std::string> HydroModel::ParameterNames() const {
  std::vector<std::string> names;
  for (const auto& t : terms_) {
    for (const auto& b : t.basis) {
      const std::string basis = b.Name();
      names.push_back(basis == "1" ? t.name : t.name + "[" + basis + "]");
    }
  }
  return names;
}

Eigen::VectorXd HydroModel::Parameters() const {
  Eigen::VectorXd p(parameter_count_);
  int k = 0;
  for (const auto& t : terms_) {
    for (double c : t.coefficients) p(k++) = c;
  }
  return p;
}

void HydroModel::SetParameters(const Eigen::VectorXd& parameters) {
  if (parameters.size() != parameter_count_) {
    throw InputError("model parameters: expected " + std::to_string(parameter_count_) +
                     " values, got " + std::to_string(parameters.size()));
  }
  int k = 0;
  for (auto& t : terms_) {
    for (double& c : t.coefficients) c = parameters(k++);
  }
}

double HydroModel::MotionFactor(const HydroTerm& term, const HydroMotion& motion, double speed,
                                bool skip_acceleration) const {
  double value = IntegerPower(speed, term.speed_power);
  for (const auto& f : term.monomial) {
    if (skip_acceleration && IsAcceleration(f.variable)) continue;
    const double x = VariableValue(f.variable, motion, reference_);
    value *= IntegerPower(f.absolute ? std::abs(x) : x, f.power);
  }
  return value;
}

double HydroModel::BasisValue(const ConditionBasis& basis, double speed,
                              const HydroCondition& condition) const {
  return IntegerPower(speed - reference_.speed, basis.speed) *
         IntegerPower(condition.draught - reference_.draught, basis.draught) *
         IntegerPower(condition.trim - reference_.trim, basis.trim);
}

namespace {
// The speed of the speed powers and of dU: the total speed, or the carriage speed where
// the model declares that basis and the motion has a carriage (SpeedBasis). A negative speed
// power at rest would divide by zero; the speed is floored at a thousandth of the reference
// speed, far below any speed at which such a term is meaningful.
double SpeedForTerms(const HydroMotion& motion, const ReferenceCondition& reference) {
  const bool carriage = reference.speed_basis == SpeedBasis::kCarriage && motion.carriage_speed > 0.0;
  return std::max(carriage ? motion.carriage_speed : motion.Speed(), 1e-3 * reference.speed);
}
}  // namespace

Vector6 HydroModel::Forces(const HydroMotion& motion, const HydroCondition& condition) const {
  const double speed = SpeedForTerms(motion, reference_);
  Vector6 tau = Vector6::Zero();
  for (const auto& t : terms_) {
    if (t.AccelerationIndex() >= 0) continue;
    double coefficient = 0.0;
    for (std::size_t b = 0; b < t.basis.size(); ++b) {
      coefficient += t.coefficients[b] * BasisValue(t.basis[b], speed, condition);
    }
    tau(static_cast<int>(t.channel)) += coefficient * MotionFactor(t, motion, speed, false);
  }
  return tau;
}

Matrix6 HydroModel::AddedMass(const HydroMotion& motion, const HydroCondition& condition) const {
  const double speed = SpeedForTerms(motion, reference_);
  Matrix6 added = Matrix6::Zero();
  for (const auto& t : terms_) {
    const int j = t.AccelerationIndex();
    if (j < 0) continue;
    double coefficient = 0.0;
    for (std::size_t b = 0; b < t.basis.size(); ++b) {
      coefficient += t.coefficients[b] * BasisValue(t.basis[b], speed, condition);
    }
    added(static_cast<int>(t.channel), j) -= coefficient * MotionFactor(t, motion, speed, true);
  }
  return added;
}

void HydroModel::Evaluate(const HydroMotion& motion, const HydroCondition& condition, Vector6* forces,
                          Matrix6* added_mass) const {
  added_mass->setZero();
  TermListEvaluator(*this).Evaluate(motion, condition, forces, added_mass);
}

TermListEvaluator::TermListEvaluator(const HydroModel& model) : model_(&model) {
  std::vector<Term> by_model_order;
  for (const auto& t : model.terms()) {
    Term term;
    term.term = &t;
    term.channel = static_cast<int>(t.channel);
    term.acceleration = t.AccelerationIndex();
    term.speed_power = t.speed_power;
    term.speed_power_slot = SlotOf(Power{-1, t.speed_power, false});
    term.first_factor = static_cast<int>(factor_slots_.size());
    for (const auto& f : t.monomial) {
      // The acceleration factor of an acceleration term is its column of M_A, not a
      // multiplier (HydroModel::MotionFactor with skip_acceleration); a force term has none.
      if (IsAcceleration(f.variable)) continue;
      factor_slots_.push_back(SlotOf(Power{static_cast<int>(f.variable), f.power, f.absolute}));
    }
    term.factor_count = static_cast<int>(factor_slots_.size()) - term.first_factor;
    const ConditionBasis& first = t.basis.front();
    term.constant_basis = t.basis.size() == 1 && first.speed == 0 && first.draught == 0 && first.trim == 0;
    by_model_order.push_back(term);
  }
  // A stable grouping: within a channel the terms keep the model's order, so each channel's
  // sum adds the same products in the same order as HydroModel::Forces.
  for (int c = 0; c < 6; ++c) {
    for (const Term& t : by_model_order) {
      if (t.acceleration < 0 && t.channel == c) terms_.push_back(t);
    }
    const int end = static_cast<int>(terms_.size());
    if (end > force_terms_) channels_.push_back({c, end});
    force_terms_ = end;
  }
  for (const Term& t : by_model_order) {
    if (t.acceleration >= 0) terms_.push_back(t);
  }
}

int TermListEvaluator::SlotOf(const Power& power) {
  const auto at = std::find(powers_.begin(), powers_.end(), power);
  if (at != powers_.end()) return static_cast<int>(at - powers_.begin());
  powers_.push_back(power);
  return static_cast<int>(powers_.size()) - 1;
}

void TermListEvaluator::Evaluate(const HydroMotion& motion, const HydroCondition& condition, Vector6* forces,
                                 Matrix6* added_mass) const {
  const ReferenceCondition& reference = model_->reference();
  const double speed = SpeedForTerms(motion, reference);
  // The motion variables once (VariableValue of each).
  std::array<double, 14> value{};
  for (int i = 0; i < 6; ++i) value[static_cast<std::size_t>(i)] = motion.nu(i);
  if (reference.surge_is_perturbation) value[kSurge] = motion.nu(kSurge) - reference.speed;
  value[static_cast<std::size_t>(MotionVariable::kSteeringAngle)] = motion.delta;
  value[static_cast<std::size_t>(MotionVariable::kHeelAngle)] = motion.phi;
  // Every power the terms use, once: IntegerPower of each, so each product below multiplies
  // the same numbers as HydroModel::MotionFactor. A model with more distinct powers than the
  // buffer holds allocates; the bundled ones are far below it (KVLCC2's 20 terms use 12).
  constexpr std::size_t kInlinePowers = 48;
  std::array<double, kInlinePowers> inline_powers;
  std::vector<double> more_powers;
  double* power = inline_powers.data();
  if (powers_.size() > kInlinePowers) {
    more_powers.resize(powers_.size());
    power = more_powers.data();
  }
  for (std::size_t k = 0; k < powers_.size(); ++k) {
    const Power& p = powers_[k];
    const double x = p.variable < 0 ? speed : value[static_cast<std::size_t>(p.variable)];
    power[k] = IntegerPower(p.absolute ? std::abs(x) : x, p.power);
  }
  const auto coefficient_of = [&](const Term& t) {
    const HydroTerm& term = *t.term;
    // The constant basis "1" is exactly 1 (IntegerPower of exponent 0); 0 + c * 1 is what
    // HydroModel::Forces forms (its coefficient sum starts at 0), kept for the same bits.
    if (t.constant_basis) return 0.0 + term.coefficients.front() * 1.0;
    double coefficient = 0.0;
    for (std::size_t b = 0; b < term.basis.size(); ++b) {
      const ConditionBasis& basis = term.basis[b];
      coefficient += term.coefficients[b] *
                     (IntegerPower(speed - reference.speed, basis.speed) *
                      IntegerPower(condition.draught - reference.draught, basis.draught) *
                      IntegerPower(condition.trim - reference.trim, basis.trim));
    }
    return coefficient;
  };
  const auto motion_factor_of = [&](const Term& t) {
    double factor = power[t.speed_power_slot];
    const int* slot = factor_slots_.data() + t.first_factor;
    for (int k = 0; k < t.factor_count; ++k) factor *= power[slot[k]];
    return factor;
  };
  forces->setZero();
  const Term* t = terms_.data();
  for (const ChannelRange& channel : channels_) {
    // The channel's sum in a register, from 0 as the model's forces start.
    double sum = 0.0;
    for (const Term* end = terms_.data() + channel.end; t != end; ++t) sum += coefficient_of(*t) * motion_factor_of(*t);
    (*forces)(channel.channel) = sum;
  }
  for (const Term* end = terms_.data() + terms_.size(); t != end; ++t) {
    (*added_mass)(t->channel, t->acceleration) -= coefficient_of(*t) * motion_factor_of(*t);
  }
}

unsigned TermListEvaluator::VaryingMassColumns() const {
  unsigned columns = 0;
  for (const Term& t : terms_) {
    if (t.acceleration < 0) continue;
    if (t.speed_power != 0 || !t.constant_basis || t.factor_count > 0) columns |= 1u << t.acceleration;
  }
  return columns;
}

Vector6 HydroModel::TotalForces(const HydroMotion& motion, const HydroCondition& condition) const {
  return Forces(motion, condition) - AddedMass(motion, condition) * motion.nu_dot;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> HydroModel::Regressors(
    const HydroMotion& motion, const HydroCondition& condition) const {
  const double speed = SpeedForTerms(motion, reference_);
  Eigen::Matrix<double, 6, Eigen::Dynamic> R =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, parameter_count_);
  int k = 0;
  for (const auto& t : terms_) {
    const double m = MotionFactor(t, motion, speed, false);
    for (const auto& b : t.basis) {
      R(static_cast<int>(t.channel), k++) = m * BasisValue(b, speed, condition);
    }
  }
  return R;
}

double DimensionalFactor(const HydroTerm& term, const NonDimensionalBasis& basis) {
  if (term.speed_power != PrimeSpeedPower(term.monomial)) {
    throw InputError("term " + term.name + ": a non-dimensional value needs the prime speed power " +
                     std::to_string(PrimeSpeedPower(term.monomial)) + ", got U_power " +
                     std::to_string(term.speed_power));
  }
  const double speed = basis.speed();
  // force_scale() carries U^2, which the term's own speed power supplies instead.
  double factor = basis.force_scale() / (speed * speed);
  const int channel = static_cast<int>(term.channel);
  if (channel >= 3) factor *= basis.length();
  for (const auto& f : term.monomial) {
    int length_power = 0;
    switch (f.variable) {
      case MotionVariable::kRollRate: case MotionVariable::kPitchRate: case MotionVariable::kYawRate:
      case MotionVariable::kSurgeAcceleration: case MotionVariable::kSwayAcceleration: case MotionVariable::kHeaveAcceleration:
        length_power = 1;
        break;
      case MotionVariable::kRollAcceleration: case MotionVariable::kPitchAcceleration: case MotionVariable::kYawAcceleration:
        length_power = 2;
        break;
      default:
        break;
    }
    factor *= IntegerPower(basis.length(), length_power * f.power);
  }
  return factor;
}

}  // namespace libsim
