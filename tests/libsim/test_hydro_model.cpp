#include "libsim/model/hydro_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "libsim/core/conventions.hpp"
#include "libsim/core/errors.hpp"

namespace libsim {
namespace {

constexpr double kExact = 1e-12;

TEST(TermNames, ParseIntoMonomials) {
  Channel channel;
  std::vector<MonomialFactor> m;
  std::string error;
  ASSERT_TRUE(ParseTermName("Yvvr", &channel, &m, &error)) << error;
  EXPECT_EQ(channel, Channel::kForceY);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].variable, MotionVariable::kSwayVelocity);
  EXPECT_EQ(m[0].power, 2);
  EXPECT_EQ(m[1].variable, MotionVariable::kYawRate);
  EXPECT_EQ(PrimeSpeedPower(m), -1);

  ASSERT_TRUE(ParseTermName("Yvav", &channel, &m, &error));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_FALSE(m[0].absolute);
  EXPECT_TRUE(m[1].absolute);

  ASSERT_TRUE(ParseTermName("Kphi", &channel, &m, &error));
  EXPECT_EQ(channel, Channel::kMomentK);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].variable, MotionVariable::kHeelAngle);
  EXPECT_EQ(PrimeSpeedPower(m), 2);

  ASSERT_TRUE(ParseTermName("Nrdot", &channel, &m, &error));
  EXPECT_EQ(m[0].variable, MotionVariable::kYawAcceleration);
  EXPECT_EQ(PrimeSpeedPower(m), 0);

  ASSERT_TRUE(ParseTermName("Zvdot", &channel, &m, &error));
  EXPECT_EQ(channel, Channel::kForceZ);

  ASSERT_TRUE(ParseTermName("Ndelta", &channel, &m, &error));
  EXPECT_EQ(m[0].variable, MotionVariable::kSteeringAngle);

  ASSERT_TRUE(ParseTermName("X0", &channel, &m, &error));
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(PrimeSpeedPower(m), 2);
}

TEST(TermNames, RejectsWhatDoesNotParse) {
  Channel channel;
  std::vector<MonomialFactor> m;
  std::string error;
  EXPECT_FALSE(ParseTermName("Qv", &channel, &m, &error));
  EXPECT_FALSE(ParseTermName("Yvx", &channel, &m, &error));
  EXPECT_THAT(error, testing::HasSubstr("position 3"));
  EXPECT_FALSE(ParseTermName("Yvdotrdot", &channel, &m, &error));  // two accelerations
  EXPECT_THROW(HydroTerm::FromName("Yz", 1.0), InputError);
}

TEST(TermNames, SpeedPowerSuffixAllowsTwoTermsOnOneMonomial) {
  const HydroTerm lift = HydroTerm::FromName("Z0", -3.0);
  const HydroTerm buoyancy = HydroTerm::FromName("Z0_U0", -100.0);
  EXPECT_EQ(lift.speed_power, 2);
  EXPECT_EQ(buoyancy.speed_power, 0);
  EXPECT_EQ(buoyancy.channel, Channel::kForceZ);
  EXPECT_EQ(HydroTerm::FromName("Yvvv_U-2", 1.0).speed_power, -2);
  const HydroModel model({2.0, 0.08, 0.0}, {lift, buoyancy});
  HydroMotion m;
  m.nu(0) = 3.0;
  EXPECT_NEAR(model.Forces(m, {0.08, 0.0})(2), -3.0 * 9.0 - 100.0, kExact);
  EXPECT_THROW(HydroTerm::FromName("Z0_Ux", 1.0), InputError);
}

TEST(ConditionBasis, NamesRoundTrip) {
  for (const char* text : {"1", "dU", "dT", "dtheta", "dU^2", "dU*dT", "dT*dtheta^3"}) {
    EXPECT_EQ(ConditionBasis::Parse(text).Name(), text);
  }
  EXPECT_THROW(ConditionBasis::Parse("dV"), InputError);
  EXPECT_THROW(ConditionBasis::Parse("dU^x"), InputError);
}

HydroModel ExampleModel() {
  std::vector<HydroTerm> terms;
  terms.push_back(HydroTerm::FromName("Yv", -20.0));
  terms.push_back(HydroTerm::FromName("Yr", 3.0));
  terms.push_back(HydroTerm::FromName("Yvvv", -60.0));
  terms.push_back(HydroTerm::FromName("Nv", -5.0));
  terms.push_back(HydroTerm::FromName("Nr", -2.0));
  auto yvdot = HydroTerm::FromName("Yvdot", -8.0);
  yvdot.basis = {ConditionBasis{}, ConditionBasis::Parse("dU")};
  yvdot.coefficients = {-8.0, 0.5};
  terms.push_back(yvdot);
  terms.push_back(HydroTerm::FromName("Yrdot", -0.7));
  terms.push_back(HydroTerm::FromName("Nvdot", -0.2));
  terms.push_back(HydroTerm::FromName("Zvdot", 0.9));
  auto z0 = HydroTerm::FromName("Z0", -10.0);
  z0.basis = {ConditionBasis{}, ConditionBasis::Parse("dT"), ConditionBasis::Parse("dtheta")};
  z0.coefficients = {-10.0, 400.0, -30.0};
  terms.push_back(z0);
  return HydroModel({3.0, 0.08, DegToRad(4.0)}, terms);
}

TEST(HydroModel, ForcesFollowThePrimeScaling) {
  const HydroModel model = ExampleModel();
  HydroMotion m;
  m.nu << 2.5, 0.2, 0.0, 0.0, 0.0, 0.1;
  const double U = m.Speed();
  const HydroCondition c{0.085, DegToRad(5.0)};
  const Vector6 f = model.Forces(m, c);
  EXPECT_NEAR(f(1), -20.0 * U * 0.2 + 3.0 * U * 0.1 - 60.0 * std::pow(0.2, 3) / U, kExact);
  EXPECT_NEAR(f(5), -5.0 * U * 0.2 - 2.0 * U * 0.1, kExact);
  EXPECT_NEAR(f(2), U * U * (-10.0 + 400.0 * 0.005 - 30.0 * DegToRad(1.0)), 1e-10);
}

TEST(HydroModel, CarriageSpeedBasisScalesWithTheCarriageSpeedInCaptiveMotion) {
  // Y = Yv U v + Yvvv v^3 / U + Yv[dU] dU U v: on the carriage basis every U is the carriage
  // speed U_c (here 2.5 m/s while the total speed is sqrt(2.5^2 + 0.3^2)); without a carriage
  // (free running) the total speed stands in for it.
  auto yv = HydroTerm::FromName("Yv", -20.0);
  yv.basis = {ConditionBasis{}, ConditionBasis::Parse("dU")};
  yv.coefficients = {-20.0, 1.5};
  const std::vector<HydroTerm> terms = {yv, HydroTerm::FromName("Yvvv", -60.0)};
  ReferenceCondition carriage_reference{3.0, 0.08, 0.0};
  carriage_reference.speed_basis = SpeedBasis::kCarriage;
  const HydroModel carriage(carriage_reference, terms);
  const HydroModel total({3.0, 0.08, 0.0}, terms);
  HydroMotion m;
  m.nu << 2.5, 0.3, 0.0, 0.0, 0.0, 0.0;
  m.carriage_speed = 2.5;
  const double Uc = 2.5, U = m.Speed(), v = 0.3;
  EXPECT_NEAR(carriage.Forces(m, {})(1), (-20.0 + 1.5 * (Uc - 3.0)) * Uc * v - 60.0 * v * v * v / Uc, kExact);
  EXPECT_NEAR(total.Forces(m, {})(1), (-20.0 + 1.5 * (U - 3.0)) * U * v - 60.0 * v * v * v / U, kExact);
  EXPECT_GT(std::abs(carriage.Forces(m, {})(1) - total.Forces(m, {})(1)), 1e-3);
  m.carriage_speed = 0.0;
  EXPECT_NEAR(carriage.Forces(m, {})(1), total.Forces(m, {})(1), kExact);
  m.carriage_speed = 2.5;
  EXPECT_TRUE((carriage.Regressors(m, {}) * carriage.Parameters()).isApprox(carriage.TotalForces(m, {}), 1e-12));
}

TEST(TermNames, SameRegressorIgnoresTheOrderOfTheVariables) {
  EXPECT_TRUE(SameRegressor(HydroTerm::FromName("Xrv", 1.0), HydroTerm::FromName("Xvr", 2.0)));
  EXPECT_TRUE(SameRegressor(HydroTerm::FromName("Yvrv", 1.0), HydroTerm::FromName("Yvvr", 2.0)));
  EXPECT_FALSE(SameRegressor(HydroTerm::FromName("Yvvr", 1.0), HydroTerm::FromName("Yvrr", 2.0)));
  EXPECT_FALSE(SameRegressor(HydroTerm::FromName("Yvr", 1.0), HydroTerm::FromName("Nvr", 2.0)));
  EXPECT_FALSE(SameRegressor(HydroTerm::FromName("Yvav", 1.0), HydroTerm::FromName("Yvv", 2.0)));
  EXPECT_FALSE(SameRegressor(HydroTerm::FromName("Z0", 1.0), HydroTerm::FromName("Z0_U0", 2.0)));
}

TEST(HydroModel, MassMatrixIsAsymmetricAndSpeedDependent) {
  const HydroModel model = ExampleModel();
  HydroMotion m;
  m.nu(0) = 4.0;
  const Matrix6 A = model.AddedMass(m, {0.08, DegToRad(4.0)});
  EXPECT_NEAR(A(1, 1), 8.0 - 0.5 * 1.0, kExact);   // -(Yvdot0 + YvdotU dU)
  EXPECT_NEAR(A(1, 5), 0.7, kExact);
  EXPECT_NEAR(A(5, 1), 0.2, kExact);
  EXPECT_NEAR(A(2, 1), -0.9, kExact);                // Zvdot != 0
  EXPECT_NE(A(1, 5), A(5, 1));
}

TEST(HydroModel, RegressorsReproduceTotalForces) {
  const HydroModel model = ExampleModel();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (int i = 0; i < 20; ++i) {
    HydroMotion m;
    m.nu << 3.0 + d(rng), d(rng), d(rng), d(rng), d(rng), d(rng);
    m.nu_dot << d(rng), d(rng), d(rng), d(rng), d(rng), d(rng);
    m.phi = d(rng);
    const HydroCondition c{0.08 + 0.01 * d(rng), DegToRad(4.0) + 0.1 * d(rng)};
    const Vector6 direct = model.TotalForces(m, c);
    const Vector6 linear = model.Regressors(m, c) * model.Parameters();
    EXPECT_TRUE(direct.isApprox(linear, 1e-12)) << direct.transpose() << " vs " << linear.transpose();
  }
}

// The flattened evaluator (the simulator's right-hand side) against the term-by-term loops
// of Forces() and AddedMass(): the same products in the same order, so equal bit for bit, on
// terms with absolute values, the rudder angle, the heel, a negative speed power, condition
// bases and a surge perturbation; and it reads the coefficients live (SetParameters).
TEST(TermListEvaluator, EqualsForcesAndAddedMassBitForBitAndSeesNewCoefficients) {
  std::vector<HydroTerm> terms = ExampleModel().terms();
  terms.push_back(HydroTerm::FromName("Yvav", -7.0));
  terms.push_back(HydroTerm::FromName("Ndelta", 1.5));
  terms.push_back(HydroTerm::FromName("Kphi", -2.5));
  terms.push_back(HydroTerm::FromName("Xu", -1.1));
  terms.push_back(HydroTerm::FromName("Xvvvv", 0.3));  // speed power -2 (prime scaling)
  for (const bool perturbation : {false, true}) {
    ReferenceCondition reference{3.0, 0.08, DegToRad(4.0)};
    reference.surge_is_perturbation = perturbation;
    HydroModel model(reference, terms);
    const TermListEvaluator evaluator(model);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-0.3, 0.3);
    for (int i = 0; i < 50; ++i) {
      HydroMotion m;
      m.nu << 3.0 + d(rng), d(rng), d(rng), d(rng), d(rng), d(rng);
      m.delta = d(rng);
      m.phi = d(rng);
      const HydroCondition c{0.08 + 0.01 * d(rng), DegToRad(4.0) + 0.1 * d(rng)};
      Vector6 forces;
      Matrix6 added = Matrix6::Zero();
      evaluator.Evaluate(m, c, &forces, &added);
      for (int k = 0; k < 6; ++k) EXPECT_EQ(forces(k), model.Forces(m, c)(k)) << k;
      const Matrix6 expected = model.AddedMass(m, c);
      for (int k = 0; k < 36; ++k) EXPECT_EQ(added(k), expected(k)) << k;
    }
    Eigen::VectorXd p = model.Parameters();
    p *= 2.0;
    model.SetParameters(p);
    HydroMotion m;
    m.nu << 3.1, 0.1, 0.0, 0.0, 0.0, 0.05;
    const HydroCondition c{0.08, DegToRad(4.0)};
    Vector6 forces;
    Matrix6 added = Matrix6::Zero();
    evaluator.Evaluate(m, c, &forces, &added);
    EXPECT_EQ(forces(1), model.Forces(m, c)(1));
    EXPECT_NE(forces(1), 0.0);
  }
}

TEST(TermListEvaluator, AModelWithMoreDistinctPowersThanTheInlineBufferGivesTheSameBits) {
  // Y v^k for k = 1..40 with their prime speed powers 2 - k and N r^k likewise: 120 distinct
  // powers (v^k, r^k and U^(2-k)), past the evaluator's inline buffer of 48, in terms that
  // alternate between the channels.
  std::vector<HydroTerm> terms;
  for (int k = 1; k <= 40; ++k) {
    terms.push_back(HydroTerm::FromName("Y" + std::string(static_cast<std::size_t>(k), 'v'), -1.0 / k));
    terms.push_back(HydroTerm::FromName("N" + std::string(static_cast<std::size_t>(k), 'r'), 0.5 / k));
  }
  const HydroModel model({3.0, 0.08, 0.0}, terms);
  const TermListEvaluator evaluator(model);
  HydroMotion m;
  m.nu << 2.9, 0.4, 0.0, 0.0, 0.0, -0.3;
  const HydroCondition c{0.08, 0.0};
  Vector6 forces;
  Matrix6 added = Matrix6::Zero();
  evaluator.Evaluate(m, c, &forces, &added);
  const Vector6 expected = model.Forces(m, c);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(forces(k), expected(k)) << k;
  EXPECT_NE(forces(kForceY), 0.0);
  EXPECT_NE(forces(kMomentN), 0.0);
}

TEST(HydroModel, PureYawGivesExactlyTheDerivativeForcesAndNoAddedMassCoriolis) {
  // Along an imposed pure yaw (u = U, v = 0, r = r_a cos wt) the model's Y and N are exactly
  // Yr U r + Yrdot rdot and Nr U r + Nrdot rdot: nothing like (Xudot) u r is added, since
  // captive derivatives already contain it (DESIGN.md section 4).
  std::vector<HydroTerm> terms{HydroTerm::FromName("Yr", 3.0), HydroTerm::FromName("Nr", -2.0),
                               HydroTerm::FromName("Yrdot", -0.7), HydroTerm::FromName("Nrdot", -1.1),
                               HydroTerm::FromName("Xudot", -0.4), HydroTerm::FromName("Yvdot", -8.0)};
  const HydroModel model({3.0, 0.08, 0.0}, terms);
  const double U = 3.0, ra = 0.08, w = 0.6;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.37 * k;
    HydroMotion m;
    m.nu(0) = U;
    m.nu(5) = ra * std::cos(w * t);
    m.nu_dot(5) = -ra * w * std::sin(w * t);
    const Vector6 f = model.TotalForces(m, {0.08, 0.0});
    EXPECT_NEAR(f(0), 0.0, kExact);
    EXPECT_NEAR(f(1), 3.0 * U * m.nu(5) - 0.7 * m.nu_dot(5), kExact);
    EXPECT_NEAR(f(5), -2.0 * U * m.nu(5) - 1.1 * m.nu_dot(5), kExact);
  }
}

TEST(HydroModel, DimensionalFactorOfPrimeAndMmgBases) {
  const double L = 7.0, d = 0.46, rho = 1000.0;
  const auto mmg = NonDimensionalBasis::MmgLd(L, d, 1.0, rho);
  EXPECT_NEAR(DimensionalFactor(HydroTerm::FromName("Yv", 0), mmg), 0.5 * rho * L * d, 1e-9);
  EXPECT_NEAR(DimensionalFactor(HydroTerm::FromName("Nr", 0), mmg), 0.5 * rho * L * d * L * L, 1e-9);
  EXPECT_NEAR(DimensionalFactor(HydroTerm::FromName("Yvvr", 0), mmg), 0.5 * rho * L * d * L, 1e-9);
  EXPECT_NEAR(DimensionalFactor(HydroTerm::FromName("Nrdot", 0), mmg), 0.5 * rho * std::pow(L, 4) * d, 1e-6);
  // Checked against the force itself: Y = 0.5 rho L d U^2 Y'vvr v'^2 r'.
  const double U = 1.3, v = 0.1, r = 0.02;
  const double prime = 0.5 * rho * L * d * U * U * 0.379 * std::pow(v / U, 2) * (r * L / U);
  HydroTerm t = HydroTerm::FromName("Yvvr", 0.379 * DimensionalFactor(HydroTerm::FromName("Yvvr", 0), mmg));
  const HydroModel model({U, d, 0.0}, {t});
  HydroMotion m;
  m.nu << std::sqrt(U * U - v * v), v, 0, 0, 0, r;
  EXPECT_NEAR(model.Forces(m, {d, 0.0})(1), prime, 1e-9);
}

}  // namespace
}  // namespace libsim
