#include "libsim/model/momentum_waterjet.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "libsim/core/errors.hpp"
#include "libsim/model/vessel.hpp"

namespace libsim {

namespace {

struct MomentumWaterjetWorkspace : ForceWorkspace {
  int thrust = 0;
  double rho = 1000.0;
};

}  // namespace

MomentumWaterjet::Flow MomentumWaterjet::FlowAt(double gross_thrust, double approach_speed, double rho) const {
  Flow flow;
  if (!(gross_thrust > 0.0)) return flow;
  const double inflow = (1.0 - inlet_wake_fraction) * approach_speed;  // the ingested momentum velocity [m/s]
  if (jet_velocity_ratio > 0.0) {
    if (!(inflow > 0.0)) {
      throw NumericalError("waterjet " + name() + ": a jet-velocity ratio needs a positive approach speed, got " +
                           std::to_string(approach_speed) + " m/s (give nozzle_diameter_m for a jet at rest)");
    }
    flow.jet_velocity = jet_velocity_ratio * inflow;
    flow.mass_flow = gross_thrust / (flow.jet_velocity - inflow);
  } else {
    // rho A V_j (V_j - u_0) = T, the positive root.
    const double area = 0.25 * std::numbers::pi * nozzle_diameter * nozzle_diameter;
    flow.jet_velocity = 0.5 * (inflow + std::sqrt(inflow * inflow + 4.0 * gross_thrust / (rho * area)));
    flow.mass_flow = rho * area * flow.jet_velocity;
  }
  return flow;
}

std::unique_ptr<ForceWorkspace> MomentumWaterjet::Bind(BindContext& context) const {
  auto w = std::make_unique<MomentumWaterjetWorkspace>();
  const Particulars& p = context.vessel().particulars;
  w->thrust = context.AddControl("thrust", ControlKind::kThrust, thrust,
                                 p.rho * p.displacement_volume * std::sqrt(kGravity / std::max(p.length, 1e-9)));
  w->rho = p.rho;
  return w;
}

void MomentumWaterjet::SetOperatingPoint(const OperatingPoint& point, ForceWorkspace* workspace) const {
  static_cast<void>(workspace);
  if (jet_velocity_ratio > 0.0 && !((1.0 - inlet_wake_fraction) * point.approach_speed > 0.0)) {
    throw InputError("waterjet " + name() + ": jet_velocity_ratio: expected a positive approach speed to refer to, got " +
                     std::to_string(point.approach_speed) + " m/s (give nozzle_diameter_m for a jet at rest)");
  }
}

void MomentumWaterjet::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                                Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& w = static_cast<const MomentumWaterjetWorkspace&>(*workspace);
  force->setZero();
  const Flow flow = FlowAt(context.control(w.thrust), context.approach_speed, w.rho);
  if (flow.mass_flow == 0.0) return;
  const Vector6 nu = context.nu();
  const Eigen::Vector3d linear = nu.head<3>(), angular = nu.tail<3>();
  // The craft's velocity at the inlet, v + omega x r_in.
  const Eigen::Vector3d at_inlet = linear + angular.cross(inlet_position);
  const double inflow = (1.0 - inlet_wake_fraction) * at_inlet.x();
  const auto [sin_delta, cos_delta] = context.SteeringSineCosine();
  const Eigen::Vector3d nozzle = flow.mass_flow * flow.jet_velocity * Eigen::Vector3d(cos_delta, -sin_delta, 0.0);
  const Eigen::Vector3d inlet(-flow.mass_flow * inflow - thrust_deduction * flow.mass_flow * (flow.jet_velocity - inflow),
                              -flow.mass_flow * at_inlet.y(), 0.0);
  force->head<3>() = nozzle + inlet;
  force->tail<3>() = nozzle_position.cross(nozzle) + inlet_position.cross(inlet);
}

void MomentumWaterjet::VisitParameters(ParameterVisitor& visitor) {
  visitor.Vector3("nozzle_position_m", "the nozzle position [x, y, z] in m", true, nozzle_position);
  visitor.Vector3("inlet_position_m", "the inlet position [x, y, z] in m", true, inlet_position);
  // Both >= 0 in the file (the writer writes the one not used as 0); Check wants exactly one > 0.
  visitor.Number({"jet_velocity_ratio", "the jet velocity ratio V_j / ((1 - w) U_0) [-]", ParameterRule::kNonNegative},
                 jet_velocity_ratio);
  visitor.Number({"nozzle_diameter_m", "the nozzle diameter [m]", ParameterRule::kNonNegative}, nozzle_diameter);
  visitor.Number({"inlet_wake_fraction", "the inlet wake fraction [-]", ParameterRule::kBelowOne}, inlet_wake_fraction);
  visitor.Number({"thrust_deduction", "the thrust deduction [-]", ParameterRule::kBelowOne}, thrust_deduction);
  visitor.Number({"thrust_N", "the gross thrust [N]", ParameterRule::kNonNegative}, thrust);
}

std::optional<ModuleProblem> MomentumWaterjet::Check(const Vessel& vessel) const {
  static_cast<void>(vessel);
  const bool ratio = jet_velocity_ratio > 0.0, diameter = nozzle_diameter > 0.0;
  if (ratio == diameter) {
    return ModuleProblem{"jet_velocity_ratio", "exactly one of jet_velocity_ratio and nozzle_diameter_m"};
  }
  if (ratio && !(jet_velocity_ratio > 1.0)) {
    return ModuleProblem{"jet_velocity_ratio", "a jet velocity ratio > 1 (a jet slower than its inflow gives no thrust)"};
  }
  return std::nullopt;
}

}  // namespace libsim
