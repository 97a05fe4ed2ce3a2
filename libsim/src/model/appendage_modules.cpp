#include "libsim/model/appendage_modules.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "libsim/core/conventions.hpp"
#include "libsim/core/errors.hpp"
#include "libsim/model/vessel.hpp"

namespace libsim {
namespace {

double Polynomial(const std::vector<double>& coefficients, double x) {
  double value = 0.0;
  for (auto it = coefficients.rbegin(); it != coefficients.rend(); ++it) value = value * x + *it;
  return value;
}

// Slots of a propeller's control and of the inflow it publishes.
struct PropellerWorkspace : ForceWorkspace {
  int rate = 0;
  int axial_speed = 0, advance_ratio = 0, thrust_coefficient = 0;
  double rho = 0.0, length = 0.0, diameter4 = 0.0;
};

struct RudderWorkspace : ForceWorkspace {
  int axial_speed = -1, advance_ratio = -1, thrust_coefficient = -1;  // -1: no propeller
  double rho = 0.0;
};

struct WaterjetWorkspace : ForceWorkspace {
  int thrust = 0;
};

}  // namespace

// ---------------------------------------------------------------------------------------
// Propeller

std::unique_ptr<ForceWorkspace> Propeller::Bind(BindContext& context) const {
  auto w = std::make_unique<PropellerWorkspace>();
  w->rate = context.AddControl("rate", ControlKind::kRate, rate, diameter > 0.0 ? 1.0 / diameter : 1.0);
  w->axial_speed = context.Publish("axial_speed");
  w->advance_ratio = context.Publish("advance_ratio");
  w->thrust_coefficient = context.Publish("thrust_coefficient");
  w->rho = context.vessel().particulars.rho;
  w->length = context.vessel().particulars.length;
  w->diameter4 = std::pow(diameter, 4);
  return w;
}

void Propeller::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                         Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& w = static_cast<const PropellerWorkspace&>(*workspace);
  const Vector12& x = context.state();
  const double u = x(kU), r = x(kR), n = context.control(w.rate);
  const double speed = context.kinematics->planar_speed();
  // Inflow (Yasukawa and Yoshimura 2015, eqs. 15-16).
  double wake_factor = 1.0 - wake_fraction;
  if (speed > 0.0 && wake_c1 > 0.0) {
    const double beta_p = context.kinematics->drift() - (position.x() / w.length) * (r * w.length / speed);
    const double c2 = beta_p > 0.0 ? wake_c2_plus : wake_c2_minus;
    wake_factor *= 1.0 + (1.0 - std::exp(-wake_c1 * std::abs(beta_p))) * (c2 - 1.0);
  }
  const double axial_speed = u * wake_factor;
  double advance_ratio = 0.0, kt = 0.0;
  if (n > 0.0) {
    advance_ratio = axial_speed / (n * diameter);
    kt = Polynomial(kt_coefficients, advance_ratio);
  }
  context.published[w.axial_speed] = axial_speed;
  context.published[w.advance_ratio] = advance_ratio;
  context.published[w.thrust_coefficient] = kt;
  const double thrust = w.rho * n * n * w.diameter4 * kt;
  const double x_force = (1.0 - thrust_deduction) * thrust;
  force->setZero();
  (*force)(kForceX) = x_force;
  (*force)(kMomentM) = position.z() * x_force;   // M = z F_x
  (*force)(kMomentN) = -position.y() * x_force;  // N = -y F_x
}

void Propeller::VisitParameters(ParameterVisitor& visitor) {
  visitor.Number({"diameter_m", "the propeller diameter [m]", ParameterRule::kPositive, true}, diameter);
  visitor.Vector3("position_m", "the propeller position [x, y, z] in m", true, position);
  visitor.Numbers("KT", "the K_T polynomial [k0, k1, ...]", true, kt_coefficients);
  visitor.Number({"thrust_deduction", "the thrust deduction [-]", ParameterRule::kBelowOne}, thrust_deduction);
  visitor.Number({"wake_fraction", "the wake fraction [-]", ParameterRule::kBelowOne}, wake_fraction);
  visitor.Number({"wake_C1", "the wake's drift constant C_1", ParameterRule::kNonNegative}, wake_c1);
  visitor.Number({"wake_C2_plus", "C_2 for beta_P > 0"}, wake_c2_plus);
  visitor.Number({"wake_C2_minus", "C_2 for beta_P < 0"}, wake_c2_minus);
  NumberParameter rate_parameter{"rate_rps", "the propeller rate [rev/s]", ParameterRule::kNonNegative};
  rate_parameter.alternative = "rate_rpm";
  rate_parameter.from_alternative = [](double rpm) { return RpmToRevolutionsPerSecond(rpm); };
  visitor.Number(rate_parameter, rate);
}

// ---------------------------------------------------------------------------------------
// Rudder

std::unique_ptr<ForceWorkspace> Rudder::Bind(BindContext& context) const {
  auto w = std::make_unique<RudderWorkspace>();
  w->rho = context.vessel().particulars.rho;
  if (!propeller.empty()) {
    w->axial_speed = context.Published(propeller, "axial_speed");
    w->advance_ratio = context.Published(propeller, "advance_ratio");
    w->thrust_coefficient = context.Published(propeller, "thrust_coefficient");
  }
  return w;
}

void Rudder::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                      Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& w = static_cast<const RudderWorkspace&>(*workspace);
  const Vector12& x = context.state();
  const double u = x(kU), r = x(kR);
  const double speed = context.kinematics->planar_speed();
  double u_r = wake_ratio * u;
  if (w.axial_speed >= 0) {
    u_r = wake_ratio * context.published[w.axial_speed];
    const double J = context.published[w.advance_ratio];
    const double kt = context.published[w.thrust_coefficient];
    if (J > 0.0 && kt > 0.0) {
      const double eta = propeller_height_ratio;
      const double increase = 1.0 + slipstream_kappa * (std::sqrt(1.0 + 8.0 * kt / (std::numbers::pi * J * J)) - 1.0);
      u_r *= std::sqrt(eta * increase * increase + (1.0 - eta));
    }
  }
  double v_r = 0.0;
  if (speed > 0.0) {
    const double beta_r = context.kinematics->drift() - effective_x * r / speed;
    const double gamma = beta_r > 0.0 ? flow_straightening_plus : flow_straightening_minus;
    v_r = speed * gamma * beta_r;
  }
  // F_N = 0.5 rho A_R U_R^2 f_alpha sin(alpha_R), alpha_R = delta - atan2(v_R, u_R)
  // (Yasukawa and Yoshimura 2015, eqs. 24-26). With U_R = |(u_R, v_R)|, U_R^2 sin(alpha_R) =
  // U_R (u_R sin(delta) - v_R cos(delta)): no inverse tangent, and no division (0 at U_R = 0).
  const auto [sin_delta, cos_delta] = context.SteeringSineCosine();
  const double inflow_speed = std::sqrt(u_r * u_r + v_r * v_r);
  const double normal =
      0.5 * w.rho * area * lift_gradient * inflow_speed * (u_r * sin_delta - v_r * cos_delta);
  Vector6& f = *force;
  f(kForceX) = -(1.0 - resistance_deduction) * normal * sin_delta;
  f(kForceY) = -(1.0 + hull_force_factor) * normal * cos_delta;
  f(kForceZ) = 0.0;
  f(kMomentK) = -position.z() * f(kForceY);
  f(kMomentM) = position.z() * f(kForceX);
  f(kMomentN) = -(position.x() + hull_force_factor * hull_force_x) * normal * cos_delta;
}

void Rudder::VisitParameters(ParameterVisitor& visitor) {
  visitor.Number({"area_m2", "the rudder area [m^2]", ParameterRule::kPositive, true}, area);
  NumberParameter lift{"lift_gradient_per_rad", "the lift gradient f_alpha [1/rad] or the aspect ratio",
                       ParameterRule::kPositive, true};
  lift.alternative = "aspect_ratio";
  // Fujii and Tsuda's formula, as in Yasukawa and Yoshimura (2015), eq. 27.
  lift.from_alternative = [](double aspect_ratio) { return 6.13 * aspect_ratio / (aspect_ratio + 2.25); };
  visitor.Number(lift, lift_gradient);
  visitor.Vector3("position_m", "the rudder position [x, y, z] in m", true, position);
  visitor.Number({"resistance_deduction", "t_R [-]"}, resistance_deduction);
  visitor.Number({"hull_force_factor", "a_H [-]"}, hull_force_factor);
  visitor.Number({"hull_force_x_m", "x_H [m]"}, hull_force_x);
  visitor.Number({"flow_straightening_plus", "gamma_R for beta_R > 0 [-]"}, flow_straightening_plus);
  visitor.Number({"flow_straightening_minus", "gamma_R for beta_R < 0 [-]"}, flow_straightening_minus);
  visitor.Number({"effective_x_m", "l_R [m]"}, effective_x);
  visitor.ModuleReference("propeller", Propeller::kModel, propeller);
  visitor.Number({"wake_ratio", "the wake ratio epsilon [-]", ParameterRule::kPositive}, wake_ratio);
  visitor.Number({"slipstream_kappa", "kappa of the slipstream [-]"}, slipstream_kappa);
  visitor.Number({"propeller_height_ratio", "eta = D_P / H_R [-]", ParameterRule::kNonNegative}, propeller_height_ratio);
}

// ---------------------------------------------------------------------------------------
// Waterjet

std::unique_ptr<ForceWorkspace> Waterjet::Bind(BindContext& context) const {
  auto w = std::make_unique<WaterjetWorkspace>();
  // The order of the thrust needed at a speed: the resistance of the displaced water at it,
  // rho g Vol per (g L)^(1/2) of speed, is only a bracket's starting scale.
  const Particulars& p = context.vessel().particulars;
  w->thrust = context.AddControl("thrust", ControlKind::kThrust, thrust,
                                 p.rho * p.displacement_volume * std::sqrt(kGravity / std::max(p.length, 1e-9)));
  return w;
}

void Waterjet::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                        Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& w = static_cast<const WaterjetWorkspace&>(*workspace);
  const double u = context.state()(kU);
  const auto [sin_delta, cos_delta] = context.SteeringSineCosine();
  const double gross = context.control(w.thrust) + thrust_slope * (u - context.approach_speed);
  const double t = (1.0 - thrust_deduction) * gross;
  const Eigen::Vector3d f(t * cos_delta, -steering_effectiveness * t * sin_delta, 0.0);
  force->head<3>() = f;
  force->tail<3>() = position.cross(f);
}

void Waterjet::VisitParameters(ParameterVisitor& visitor) {
  visitor.Vector3("position_m", "the nozzle position [x, y, z] in m", true, position);
  visitor.Number({"thrust_deduction", "the thrust deduction [-]", ParameterRule::kBelowOne}, thrust_deduction);
  visitor.Number({"thrust_N", "the gross thrust [N]", ParameterRule::kNonNegative}, thrust);
  visitor.Number({"thrust_slope_Nspm", "dT/du [N s/m]"}, thrust_slope);
  visitor.Number({"steering_effectiveness", "the steering effectiveness [-]", ParameterRule::kNonNegative},
                 steering_effectiveness);
}

}  // namespace libsim
