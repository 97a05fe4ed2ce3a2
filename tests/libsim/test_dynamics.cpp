#include "libsim/dynamics/dynamics.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "libsim/core/conventions.hpp"
#include "libsim/io/vessel_io.hpp"
#include "libsim/model/rigid_body.hpp"
#include "test_vessels.hpp"

namespace libsim {
namespace {

using testing_vessels::ExampleMass;
using testing_vessels::SymmetricVessel;

constexpr double kExact = 1e-12;

TEST(RigidBody, MassMatrixIsSymmetricPositiveDefinite) {
  const Matrix6 M = RigidBodyMassMatrix(ExampleMass());
  EXPECT_TRUE(M.isApprox(M.transpose(), kExact));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(M).eigenvalues().minCoeff(), 0.0);
  // Parallel-axis theorem on the yaw inertia about the COR: Izz + m (xG^2 + yG^2).
  EXPECT_NEAR(M(5, 5), 2.0 + 11.5 * 0.05 * 0.05, kExact);
}

TEST(RigidBody, CoriolisForcesDoNoWork) {
  // nu . C_RB(nu) nu = 0 for every nu: the Coriolis-centripetal forces conserve kinetic
  // energy (Fossen 2011, property 3.2).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  const MassProperties mp = ExampleMass();
  for (int i = 0; i < 100; ++i) {
    Vector6 nu;
    for (int k = 0; k < 6; ++k) nu(k) = d(rng);
    EXPECT_NEAR(nu.dot(RigidBodyCoriolisForce(mp, nu)), 0.0, 1e-12 * nu.squaredNorm() * 10.0);
  }
}

TEST(RigidBody, SteadyTurnNeedsTheCentripetalForce) {
  // A body at its CG moving at u with yaw rate r needs a side force m u r (to starboard for
  // r > 0): C_RB(nu) nu holds exactly that.
  MassProperties mp;
  mp.mass = 100.0;
  mp.inertia_about_cg.diagonal() << 1, 1, 1;
  Vector6 nu = Vector6::Zero();
  nu(0) = 3.0;
  nu(5) = 0.2;
  const Vector6 c = RigidBodyCoriolisForce(mp, nu);
  EXPECT_NEAR(c(1), 100.0 * 3.0 * 0.2, kExact);
  EXPECT_NEAR(c(0), 0.0, kExact);
}

TEST(Dynamics, SymmetricCraftRunningStraightHasNoSwayYawOrRoll) {
  const Vessel vessel = SymmetricVessel();
  Dynamics dynamics(vessel);
  dynamics.SetPropulsion(dynamics.PropulsionForApproachSpeed(3.0));
  const Vector12 x = dynamics.StraightRunningState(3.0);
  ForceBreakdown f;
  const Vector6 a = dynamics.Accelerations(x, 0.0, &f);
  EXPECT_EQ(f.Total()(1), 0.0);
  EXPECT_EQ(f.Total()(3), 0.0);
  EXPECT_EQ(f.Total()(5), 0.0);
  EXPECT_EQ(a(1), 0.0);
  EXPECT_EQ(a(3), 0.0);
  EXPECT_EQ(a(5), 0.0);
  // The propeller rate found balances the resistance: no net surge force (the bisection
  // stops at 1e-12 relative on the rate; the resistance is about 20 N).
  EXPECT_NEAR(f.Total()(0), 0.0, 1e-9);
  EXPECT_GT(dynamics.propulsion().propeller_rates[0], 0.0);
}

TEST(Dynamics, MirroredStateGivesMirroredForces) {
  // Reflecting the motion in the centre plane (v, p, r, phi, delta -> -) reflects Y, K, N and
  // keeps X, Z, M: a port turn is the mirror of a starboard turn.
  const Vessel vessel = SymmetricVessel();
  Dynamics dynamics(vessel);
  dynamics.SetPropulsion(dynamics.PropulsionForApproachSpeed(3.0));
  Vector12 x = dynamics.StraightRunningState(3.0);
  x(3) = 0.05;
  x(7) = -0.2;
  x(9) = 0.03;
  x(11) = 0.15;
  Vector12 mirrored = x;
  for (int i : {3, 5, 7, 9, 11}) mirrored(i) = -x(i);
  const Vector6 f = dynamics.Forces(x, 0.2).Total();
  const Vector6 g = dynamics.Forces(mirrored, -0.2).Total();
  for (int i : {0, 2, 4}) EXPECT_NEAR(f(i), g(i), 1e-12 * (1.0 + std::abs(f(i))));
  for (int i : {1, 3, 5}) EXPECT_NEAR(f(i), -g(i), 1e-12 * (1.0 + std::abs(f(i))));
}

TEST(Dynamics, PositiveRudderTurnsToStarboard) {
  const Vessel vessel = SymmetricVessel();
  Dynamics dynamics(vessel);
  dynamics.SetPropulsion(dynamics.PropulsionForApproachSpeed(3.0));
  const Vector12 x = dynamics.StraightRunningState(3.0);
  const ForceBreakdown f = dynamics.Forces(x, DegToRad(20.0));
  EXPECT_LT(f.Of(vessel, "rudder")(1), 0.0);  // side force to port at the stern
  EXPECT_GT(f.Of(vessel, "rudder")(5), 0.0);  // yaw moment to starboard
  EXPECT_GT(dynamics.Accelerations(x, DegToRad(20.0))(5), 0.0);
}

// ---------------------------------------------------------------------------------------
// The low-rank mass-matrix solve (MassSolve::kLowRankUpdate) against the LU of the same
// mass matrix.

// The accelerations by Eigen's partial-pivoting LU of the active block of the assembled mass
// matrix, the right-hand side assembled as Dynamics does (module forces less the rigid-body
// Coriolis force).
Vector6 AccelerationsByLu(const Dynamics& d, const Vector12& x, double delta) {
  const Vessel& v = d.vessel();
  const Matrix6 mass = d.MassMatrix(x, delta);
  const Vector6 nu = x.segment<6>(kNu);
  Vector6 rhs = d.Forces(x, delta).Total();
  if (!v.rigid_body_coriolis_in_hull) rhs -= RigidBodyCoriolisForce(v.mass, nu);
  std::vector<int> active;
  for (int i = 0; i < 6; ++i) {
    if (v.active_dofs[static_cast<std::size_t>(i)]) active.push_back(i);
  }
  Vector6 out = Vector6::Zero();
  if (active.size() == 6) return mass.partialPivLu().solve(rhs);
  const auto n = static_cast<Eigen::Index>(active.size());
  Eigen::MatrixXd m(n, n);
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    r(i) = rhs(active[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = mass(active[static_cast<std::size_t>(i)], active[static_cast<std::size_t>(j)]);
  }
  const Eigen::VectorXd a = m.partialPivLu().solve(r);
  for (Eigen::Index i = 0; i < n; ++i) out(active[static_cast<std::size_t>(i)]) = a(i);
  return out;
}

// States around straight running at the service speed: speed from 0.5 to 1.5 times it, drift
// to +-15 deg, yaw rate to +-0.5 U/L, heave, roll and pitch velocities, heel, sinkage and
// trim, and a steering angle to +-20 deg.
std::vector<std::pair<Vector12, double>> RandomStates(const Dynamics& d, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double U0 = d.vessel().particulars.service_speed;
  const double L = d.vessel().particulars.length;
  std::vector<std::pair<Vector12, double>> out;
  for (int k = 0; k < count; ++k) {
    const double U = U0 * (1.0 + 0.5 * unit(rng));
    const double beta = DegToRad(15.0) * unit(rng);
    Vector12 x = d.StraightRunningState(U);
    x(kU) = U * std::cos(beta);
    x(kV) = U * std::sin(beta);
    x(kR) = 0.5 * U / L * unit(rng);
    x(kW) = 0.02 * U * unit(rng);
    x(kP) = 0.2 * unit(rng);
    x(kQ) = 0.1 * unit(rng);
    x(kPhi) = DegToRad(5.0) * unit(rng);
    x(kZ) = 0.01 * L * unit(rng);
    x(kTheta) += DegToRad(1.0) * unit(rng);
    out.emplace_back(x, DegToRad(20.0) * unit(rng));
  }
  return out;
}

// Dynamics::Accelerations and the LU agree to 1e-12 relative (the norm of the difference over
// the norm of the LU's accelerations) at every state; returns the largest relative difference.
double CompareWithLu(const Dynamics& d, const std::vector<std::pair<Vector12, double>>& states) {
  double worst = 0.0;
  for (const auto& [x, delta] : states) {
    const Vector6 lu = AccelerationsByLu(d, x, delta);
    const Vector6 a = d.Accelerations(x, delta);
    const double relative = (a - lu).norm() / lu.norm();
    EXPECT_LE(relative, 1e-12) << "state " << x.transpose() << ", delta " << delta;
    worst = std::max(worst, relative);
  }
  return worst;
}

HydroTerm TermWithBasis(const std::string& name, std::vector<ConditionBasis> basis, std::vector<double> coefficients) {
  HydroTerm t = HydroTerm::FromName(name, 0.0);
  t.basis = std::move(basis);
  t.coefficients = std::move(coefficients);
  return t;
}

// The symmetric craft with some of its acceleration terms given a speed dependence (a dU or
// dU^2 basis function), so that their columns of the mass matrix vary.
Vessel SymmetricVesselVarying(const std::vector<std::string>& varying_terms) {
  Vessel v = SymmetricVessel();
  std::vector<HydroTerm> terms = v.Hull().terms();
  for (HydroTerm& t : terms) {
    for (const std::string& name : varying_terms) {
      if (t.name == name) {
        const double c = t.coefficients.front();
        t = TermWithBasis(name, {ConditionBasis{}, ConditionBasis{1, 0, 0}, ConditionBasis{2, 0, 0}},
                          {c, 0.2 * c, -0.1 * c});
      }
    }
  }
  v.Hull() = HydroModel(v.Hull().reference(), terms);
  return v;
}

TEST(MassSolve, PlaningTestCraftUpdatesItsSwayColumnAndAgreesWithTheLu) {
  // Its only acceleration term with a speed dependence is Yvdot (basis dU^2): column sway.
  const Vessel v = LoadVesselFile(PLANING_SOURCE_DIR "/tests/data/vessels/planing_test_craft.yaml");
  const Dynamics d(v);
  EXPECT_EQ(d.mass_solve(), MassSolve::kLowRankUpdate);
  EXPECT_EQ(d.varying_mass_columns(), 1u << kSway);
  const double worst = CompareWithLu(d, RandomStates(d, 200, 11));
  std::ostringstream text;
  text << worst;
  RecordProperty("worst_relative_difference", text.str());
}

TEST(MassSolve, TwoVaryingColumnsOnReducedDofsAgreeWithTheLu) {
  // Yvdot and Nrdot depend on the speed; Xudot, Zwdot, Kpdot, Mqdot do not.
  Vessel v = SymmetricVesselVarying({"Yvdot", "Nrdot"});
  {
    const Dynamics d(v);
    EXPECT_EQ(d.mass_solve(), MassSolve::kLowRankUpdate);
    EXPECT_EQ(d.varying_mass_columns(), (1u << kSway) | (1u << kYaw));
    CompareWithLu(d, RandomStates(d, 200, 12));
  }
  // The same with heave and pitch frozen (the active block is 4 x 4).
  v.active_dofs[kHeave] = false;
  v.active_dofs[kPitch] = false;
  const Dynamics d(v);
  EXPECT_EQ(d.mass_solve(), MassSolve::kLowRankUpdate);
  for (const auto& [x, delta] : RandomStates(d, 50, 13)) {
    const Vector6 a = d.Accelerations(x, delta);
    EXPECT_EQ(a(kHeave), 0.0);
    EXPECT_EQ(a(kPitch), 0.0);
  }
  CompareWithLu(d, RandomStates(d, 200, 14));
}

TEST(MassSolve, AVaryingColumnOfAFrozenDofDoesNotCount) {
  // Zwdot varies, but heave is frozen: its column is outside the active block.
  Vessel v = SymmetricVesselVarying({"Zwdot"});
  v.active_dofs[kHeave] = false;
  const Dynamics d(v);
  EXPECT_EQ(d.mass_solve(), MassSolve::kConstant);
  EXPECT_EQ(d.varying_mass_columns(), 0u);
}

TEST(MassSolve, ThreeVaryingColumnsFactorizeAtEveryCall) {
  const Vessel v = SymmetricVesselVarying({"Xudot", "Yvdot", "Nrdot"});
  const Dynamics d(v);
  EXPECT_EQ(d.mass_solve(), MassSolve::kFactorizeEachCall);
  CompareWithLu(d, RandomStates(d, 50, 15));
}

TEST(MassSolve, ConstantMassMatrixKeepsTheFactorization) {
  const Vessel v = SymmetricVessel();
  const Dynamics d(v);
  EXPECT_EQ(d.mass_solve(), MassSolve::kConstant);
  CompareWithLu(d, RandomStates(d, 50, 16));
}

TEST(MassSolve, StripTheoryFactorizesAtEveryCall) {
  // A strip-theory module declares every column of its mass matrix varying.
  const Vessel v = LoadVesselFile(PLANING_SOURCE_DIR "/vessels/fridsma_20deg_model_a_strip.yaml");
  const Dynamics d(v);
  EXPECT_EQ(d.mass_solve(), MassSolve::kFactorizeEachCall);
}

TEST(MassSolve, ParametersChangedAfterBindTakeANewReference) {
  // Dynamics refers to the vessel; a fit or a sweep changes its coefficients between
  // evaluations, the constant columns included (Xudot here).
  Vessel v = SymmetricVesselVarying({"Yvdot"});
  const Dynamics d(v);
  ASSERT_EQ(d.mass_solve(), MassSolve::kLowRankUpdate);
  const auto states = RandomStates(d, 20, 17);
  CompareWithLu(d, states);
  const HydroTerm* xudot = v.Hull().Find("Xudot");
  ASSERT_NE(xudot, nullptr);
  Eigen::VectorXd p = v.Hull().Parameters();
  const std::vector<std::string> names = v.Hull().ParameterNames();
  const auto at = std::find(names.begin(), names.end(), "Xudot") - names.begin();
  p(at) *= 3.0;
  v.Hull().SetParameters(p);
  CompareWithLu(d, states);
}

TEST(MassSolve, IllConditionedCapacitanceFallsBackToTheLu) {
  // Yvdot's dU^2 coefficient is chosen so that the mass matrix at dU = 1 m/s is a millionth
  // of the way from singular (its determinant 1e-6 of the one without the dU^2 term; the
  // determinant is linear in M(sway, sway)). The capacitance C = det M / det M0 is then
  // about 1e-6 and the update would cancel about six digits: the solve must be the LU's, bit
  // for bit.
  Vessel v = SymmetricVessel();
  const double U = v.particulars.service_speed + 1.0;
  Matrix6 base;
  {
    const Dynamics d(v);
    base = d.MassMatrix(d.StraightRunningState(U), 0.0);
  }
  Eigen::Matrix<double, 5, 5> minor;
  for (int i = 0, a = 0; i < 6; ++i) {
    if (i == kSway) continue;
    for (int j = 0, b = 0; j < 6; ++j) {
      if (j == kSway) continue;
      minor(a, b++) = base(i, j);
    }
    ++a;
  }
  // M(sway, sway) gains -c2 dU^2 (the term's -coefficient times its basis).
  const double dU = U - v.Hull().reference().speed;
  const double c2 = base.determinant() / minor.determinant() * (1.0 - 1e-6) / (dU * dU);
  std::vector<HydroTerm> terms = v.Hull().terms();
  for (HydroTerm& t : terms) {
    if (t.name == "Yvdot") t = TermWithBasis("Yvdot", {ConditionBasis{}, ConditionBasis{2, 0, 0}}, {t.coefficients.front(), c2});
  }
  v.Hull() = HydroModel(v.Hull().reference(), terms);
  const Dynamics d(v);
  ASSERT_EQ(d.mass_solve(), MassSolve::kLowRankUpdate);
  const Vector12 x = d.StraightRunningState(U);
  const Matrix6 mass = d.MassMatrix(x, 0.0);
  EXPECT_NEAR(mass.determinant() / base.determinant(), 1e-6, 1e-9);
  const Vector6 lu = AccelerationsByLu(d, x, 0.0);
  const Vector6 a = d.Accelerations(x, 0.0);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a(i), lu(i)) << "dof " << i;
}

// ---------------------------------------------------------------------------------------
// Work the right-hand side leaves out: modules whose force is exactly zero, and the sine and
// cosine of a steering angle that did not change.

// The symmetric craft with its restoring springs and damping at zero (a vessel file that
// names them without hydrostatic data, as the KVLCC2 MMG file does), all six dofs free.
Vessel SymmetricVesselWithoutSprings() {
  Vessel v = SymmetricVessel();
  auto* restoring = v.forces.All<HydrostaticRestoring>().front();
  restoring->waterplane_area = 0.0;
  restoring->gm_transverse = 0.0;
  restoring->gm_longitudinal = 0.0;
  return v;
}

// Dynamics solves a mass matrix met for the first time by its LU and the same matrix met
// again by its inverse (Solve), which differ in the last bits. The symmetric craft's mass
// matrix is constant; one evaluation, at a rudder angle used nowhere else, puts a workspace on
// the inverse path, so that the workspaces compared bit for bit below all take it.
void PastTheFirstSolve(const Dynamics& d) { static_cast<void>(d.Derivative(d.StraightRunningState(3.0), 1.0)); }

TEST(Dynamics, ModulesWithoutStiffnessAreLeftOutOfTheRightHandSideWithTheSameResult) {
  const Vessel springless = SymmetricVesselWithoutSprings();
  Vessel without = springless;
  ASSERT_TRUE(without.forces.Remove(HydrostaticRestoring::kDefaultName));
  ASSERT_TRUE(without.forces.Remove(LinearDamping::kDefaultName));
  const Dynamics with_modules(springless), without_modules(without);
  PastTheFirstSolve(with_modules);
  PastTheFirstSolve(without_modules);
  for (const auto& [x, delta] : RandomStates(with_modules, 50, 3)) {
    // With a breakdown every module is evaluated; without one the two are left out.
    ForceBreakdown f;
    const Vector12 evaluated = with_modules.Derivative(x, delta, &f);
    const Vector12 a = with_modules.Derivative(x, delta), b = without_modules.Derivative(x, delta);
    for (int i = 0; i < 12; ++i) {
      EXPECT_EQ(a(i), evaluated(i)) << "component " << i << " at " << x.transpose();
      EXPECT_EQ(a(i), b(i)) << "component " << i << " at " << x.transpose();
    }
    // The breakdown lists them, with their (zero) forces.
    ASSERT_EQ(f.modules.size(), springless.forces.size());
    EXPECT_EQ(f.Of(springless, HydrostaticRestoring::kDefaultName).norm(), 0.0);
    EXPECT_EQ(f.Of(springless, LinearDamping::kDefaultName).norm(), 0.0);
  }
}

TEST(Dynamics, ModulesThatAreLeftOutAreExactlyThoseWithoutForce) {
  // Without a breakdown Dynamics leaves out the modules that vanish; with one it evaluates
  // them all. The two must agree bit for bit on the craft with springs (where restoring and
  // damping act and must stay in) and on the craft without them (where both are left out).
  for (const Vessel& vessel : {SymmetricVessel(), SymmetricVesselWithoutSprings()}) {
    const Dynamics d(vessel);
    PastTheFirstSolve(d);
    double largest_restoring = 0.0;
    for (const auto& [x, delta] : RandomStates(d, 50, 4)) {
      ForceBreakdown f;
      const Vector12 evaluated = d.Derivative(x, delta, &f);
      const Vector12 a = d.Derivative(x, delta);
      for (int i = 0; i < 12; ++i) EXPECT_EQ(a(i), evaluated(i)) << vessel.name << ", component " << i;
      largest_restoring = std::max(largest_restoring, f.Of(vessel, HydrostaticRestoring::kDefaultName).norm());
    }
    const bool sprung = vessel.forces.All<HydrostaticRestoring>().front()->waterplane_area > 0.0;
    const int restoring = vessel.forces.IndexOf(HydrostaticRestoring::kDefaultName);
    const int damping = vessel.forces.IndexOf(LinearDamping::kDefaultName);
    if (sprung) {
      EXPECT_GT(largest_restoring, 0.0);
      EXPECT_FALSE(d.LeavesOut(static_cast<std::size_t>(restoring)));
      EXPECT_FALSE(d.LeavesOut(static_cast<std::size_t>(damping)));
    } else {
      EXPECT_EQ(largest_restoring, 0.0);
      EXPECT_TRUE(d.LeavesOut(static_cast<std::size_t>(restoring)));
      EXPECT_TRUE(d.LeavesOut(static_cast<std::size_t>(damping)));
    }
    for (std::size_t i = 0; i < vessel.forces.size(); ++i) {
      if (static_cast<int>(i) != restoring && static_cast<int>(i) != damping) {
        EXPECT_FALSE(d.LeavesOut(i)) << i;
      }
    }
  }
}

TEST(SineCosineCache, GivesStdSinAndCosForEveryAngleIncludingRepeatsSignedZerosAndNan) {
  SineCosineCache cache;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double angle : {0.0, 0.3, 0.3, -0.3, 0.3, -0.0, -0.0, 0.0, 1e-300, nan, nan, 0.0, 2.0, -2.0, 2.0}) {
    const SineCosineCache::Value v = cache.At(angle);
    const double s = std::sin(angle), c = std::cos(angle);
    if (std::isnan(angle)) {
      EXPECT_TRUE(std::isnan(v.sin) && std::isnan(v.cos));
      continue;
    }
    EXPECT_EQ(v.sin, s) << angle;
    EXPECT_EQ(std::signbit(v.sin), std::signbit(s)) << angle;
    EXPECT_EQ(v.cos, c) << angle;
  }
}

TEST(Dynamics, RudderAnglesThatComeBackGiveTheSameDerivativeAsAFreshWorkspace) {
  // One workspace evaluated along rudder angles that repeat, change sign and return, against
  // a new workspace for each evaluation (whose cache has seen nothing): bit for bit.
  const Vessel vessel = SymmetricVessel();
  const Dynamics kept(vessel);
  PastTheFirstSolve(kept);
  const Vector12 x = RandomStates(kept, 1, 5).front().first;
  for (double delta_deg : {20.0, 20.0, -20.0, 0.0, -0.0, 20.0, 35.0, 35.0, 20.0}) {
    const Dynamics fresh(vessel);
    PastTheFirstSolve(fresh);
    const Vector12 a = kept.Derivative(x, DegToRad(delta_deg)), b = fresh.Derivative(x, DegToRad(delta_deg));
    for (int i = 0; i < 12; ++i) EXPECT_EQ(a(i), b(i)) << "component " << i << ", delta " << delta_deg << " deg";
    // The angle the kept workspace's rudder used, from its own forces: X_R / Y_R =
    // (1 - t_R) sin(delta) / ((1 + a_H) cos(delta)), so a sine and cosine kept from another
    // angle (which both workspaces could share) would show here.
    const Vector6 f = kept.Forces(x, DegToRad(delta_deg)).Of(vessel, Rudder::kDefaultName);
    const Rudder& rudder = *vessel.forces.All<Rudder>().front();
    const double tan_used = f(kForceX) * (1.0 + rudder.hull_force_factor) / (f(kForceY) * (1.0 - rudder.resistance_deduction));
    EXPECT_NEAR(tan_used, std::tan(DegToRad(delta_deg)), 1e-12) << "delta " << delta_deg << " deg";
  }
}

}  // namespace
}  // namespace libsim
