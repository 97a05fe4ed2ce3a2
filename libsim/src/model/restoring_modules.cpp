#include "libsim/model/restoring_modules.hpp"

#include <cmath>

#include "libsim/model/hull_modules.hpp"
#include "libsim/model/rigid_body.hpp"
#include "libsim/model/vessel.hpp"

namespace libsim {
namespace {

// Stiffnesses [N/m, N m/rad, N m/rad] of heave, roll and pitch.
struct Stiffness : ForceWorkspace {
  double heave = 0.0, roll = 0.0, pitch = 0.0;
};

void PublishStiffness(BindContext& context, const Stiffness& s) {
  context.Publish("stiffness_heave", s.heave);
  context.Publish("stiffness_roll", s.roll);
  context.Publish("stiffness_pitch", s.pitch);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// HydrostaticRestoring

std::optional<double> HydrostaticRestoring::DesignTrim(const Vessel& vessel) const {
  static_cast<void>(vessel);
  return equilibrium_trim;
}

std::unique_ptr<ForceWorkspace> HydrostaticRestoring::Bind(BindContext& context) const {
  const Particulars& p = context.vessel().particulars;
  const double rho_g = p.rho * kGravity;
  auto s = std::make_unique<Stiffness>();
  s->heave = rho_g * waterplane_area;
  s->roll = rho_g * p.displacement_volume * gm_transverse;
  s->pitch = rho_g * p.displacement_volume * gm_longitudinal;
  PublishStiffness(context, *s);
  return s;
}

void HydrostaticRestoring::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                                    Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& s = static_cast<const Stiffness&>(*workspace);
  const Vector12& x = context.state();
  const Eigen::Matrix3d& R = context.kinematics->rotation();
  const Eigen::Vector3d heave_n(0.0, 0.0, -s.heave * x(kZ));
  force->head<3>() = R.transpose() * heave_n;
  (*force)(kMomentK) = -s.roll * context.kinematics->sin_phi();
  (*force)(kMomentM) = -s.pitch * std::sin(x(kTheta) - equilibrium_trim);
  (*force)(kMomentN) = 0.0;
}

bool HydrostaticRestoring::Vanishes(const ForceWorkspace* workspace) const {
  const auto& s = static_cast<const Stiffness&>(*workspace);
  return s.heave == 0.0 && s.roll == 0.0 && s.pitch == 0.0;
}

void HydrostaticRestoring::VisitParameters(ParameterVisitor& visitor) {
  visitor.Number({"waterplane_area_m2", "the waterplane area [m^2]", ParameterRule::kNonNegative}, waterplane_area);
  visitor.Number({"GM_T_m", "the transverse metacentric height [m]"}, gm_transverse);
  visitor.Number({"GM_L_m", "the longitudinal metacentric height [m]"}, gm_longitudinal);
  NumberParameter trim{"equilibrium_trim_deg", "the equilibrium trim [deg]"};
  trim.degrees = true;
  visitor.Number(trim, equilibrium_trim);
}

std::optional<ModuleProblem> HydrostaticRestoring::Check(const Vessel& vessel) const {
  const auto& active = vessel.active_dofs;
  if (active[kHeave] && !(waterplane_area > 0.0)) {
    return ModuleProblem{"waterplane_area_m2", "a positive waterplane area because heave is an active dof (give it or freeze the dof)"};
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// Weight

std::optional<double> Weight::DesignTrim(const Vessel& vessel) const {
  for (const auto* hull : vessel.forces.All<HullTermList>()) return hull->hydro.reference().trim;
  return 0.0;
}

namespace {
struct WeightWorkspace : Stiffness {
  MassProperties mass;
};
}  // namespace

std::unique_ptr<ForceWorkspace> Weight::Bind(BindContext& context) const {
  const Particulars& p = context.vessel().particulars;
  auto s = std::make_unique<WeightWorkspace>();
  s->mass = context.vessel().mass;
  // Central differences at each term list's reference condition (steps small against the
  // test ranges): c_z = -dZ/dT, c_phi = -dK/dphi, c_theta = -dM/dtheta.
  for (const ForceModule* m : context.EarlierModules()) {
    const auto* hull = dynamic_cast<const HullTermList*>(m);
    if (hull == nullptr) continue;
    const HydroModel& model = hull->hydro;
    HydroMotion motion;
    motion.nu(kSurge) = model.reference().speed;
    const HydroCondition c{model.reference().draught, model.reference().trim};
    const double dT = 1e-4 * p.length, dangle = 1e-4;
    HydroCondition up = c, down = c;
    up.draught += dT;
    down.draught -= dT;
    s->heave += -(model.Forces(motion, up)(kForceZ) - model.Forces(motion, down)(kForceZ)) / (2 * dT);
    HydroMotion heel_up = motion, heel_down = motion;
    heel_up.phi = dangle;
    heel_down.phi = -dangle;
    s->roll += -(model.Forces(heel_up, c)(kMomentK) - model.Forces(heel_down, c)(kMomentK)) / (2 * dangle);
    up = c;
    down = c;
    up.trim += dangle;
    down.trim -= dangle;
    s->pitch += -(model.Forces(motion, up)(kMomentM) - model.Forces(motion, down)(kMomentM)) / (2 * dangle);
  }
  PublishStiffness(context, *s);
  return s;
}

void Weight::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                      Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& w = static_cast<const WeightWorkspace&>(*workspace);
  *force = WeightForce(w.mass, context.kinematics->DownInBody());
}

// ---------------------------------------------------------------------------------------
// LinearDamping

namespace {
struct DampingWorkspace : ForceWorkspace {
  Stiffness stiffness;
  double heave = 0.0, roll = 0.0, pitch = 0.0;  // coefficients b [N s/m, N m s/rad]
};
}  // namespace

std::unique_ptr<ForceWorkspace> LinearDamping::Bind(BindContext& context) const {
  auto w = std::make_unique<DampingWorkspace>();
  w->stiffness.heave = context.SumPublished("stiffness_heave");
  w->stiffness.roll = context.SumPublished("stiffness_roll");
  w->stiffness.pitch = context.SumPublished("stiffness_pitch");
  return w;
}

void LinearDamping::SetOperatingPoint(const OperatingPoint& point, ForceWorkspace* workspace) const {
  auto& w = static_cast<DampingWorkspace&>(*workspace);
  auto coefficient = [&](double kappa, double stiffness, int dof) {
    const double inertia = point.mass_matrix(dof, dof);
    return stiffness > 0.0 && inertia > 0.0 ? 2.0 * kappa * std::sqrt(inertia * stiffness) : 0.0;
  };
  w.heave = coefficient(kappa_heave, w.stiffness.heave, kHeave);
  w.roll = coefficient(kappa_roll, w.stiffness.roll, kRoll);
  w.pitch = coefficient(kappa_pitch, w.stiffness.pitch, kPitch);
}

void LinearDamping::Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                             Matrix6* added_mass) const {
  static_cast<void>(added_mass);
  const auto& w = static_cast<const DampingWorkspace&>(*workspace);
  const Vector12& x = context.state();
  const Eigen::Matrix3d& R = context.kinematics->rotation();
  // Heave damping acts on the earth-vertical velocity of the COR, which is zero in steady
  // trimmed running (body w is not: it is u tan(theta) there).
  const Eigen::Vector3d heave_damping_n(0.0, 0.0, -w.heave * R.row(2).dot(x.segment<3>(kU)));
  force->head<3>() = R.transpose() * heave_damping_n;
  (*force)(kMomentK) = -w.roll * x(kP);
  (*force)(kMomentM) = -w.pitch * x(kQ);
  (*force)(kMomentN) = 0.0;
}

bool LinearDamping::Vanishes(const ForceWorkspace* workspace) const {
  const auto& w = static_cast<const DampingWorkspace&>(*workspace);
  return w.heave == 0.0 && w.roll == 0.0 && w.pitch == 0.0;
}

void LinearDamping::VisitParameters(ParameterVisitor& visitor) {
  visitor.Number({"kappa_heave", "the heave damping factor [-]", ParameterRule::kNonNegative}, kappa_heave);
  visitor.Number({"kappa_roll", "the roll damping factor [-]", ParameterRule::kNonNegative}, kappa_roll);
  visitor.Number({"kappa_pitch", "the pitch damping factor [-]", ParameterRule::kNonNegative}, kappa_pitch);
}

}  // namespace libsim
