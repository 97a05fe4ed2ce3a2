// A force module added from outside the library (tests/libsim/modules/constant_force.*): one
// header, one source file and the registration line below make it a model that vessel files
// name, and it appears in the force breakdown, the time-series columns, the named parameters
// and the written vessel file, and acts on the motion.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "libsim/dynamics/dynamics.hpp"
#include "libsim/core/errors.hpp"
#include "libsim/model/force_module.hpp"
#include "libsim/io/vessel_io.hpp"
#include "libsim/model/vessel_parameters.hpp"
#include "modules/constant_force.hpp"

namespace libsim {
namespace {

using testing::Contains;
using testing::HasSubstr;
using testing_modules::ConstantForce;

// The registration line.
const ForceModelRegistration<ConstantForce> kRegistered;

// A module that counts its evaluations; its force is zero, and it says so through Vanishes
// unless told otherwise.
struct CountedZeroForce : ForceModuleBase<CountedZeroForce> {
  static constexpr const char* kModel = "counted_zero_force";
  static constexpr const char* kDefaultName = "counted";
  std::shared_ptr<int> evaluations = std::make_shared<int>(0);
  bool says_it_vanishes = true;

  bool ActsInCaptiveMode() const override { return true; }
  std::unique_ptr<ForceWorkspace> Bind(BindContext& context) const override {
    static_cast<void>(context);
    return nullptr;
  }
  bool Vanishes(const ForceWorkspace* workspace) const override {
    static_cast<void>(workspace);
    return says_it_vanishes;
  }
  void Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* out,
                Matrix6* added_mass) const override {
    static_cast<void>(context);
    static_cast<void>(workspace);
    static_cast<void>(added_mass);
    ++*evaluations;
    out->setZero();
  }
  void VisitParameters(ParameterVisitor& visitor) override { static_cast<void>(visitor); }
  bool operator==(const CountedZeroForce&) const = default;
};

// A box-like craft in the forces: layout: an empty term list with one added-mass term,
// hydrostatic restoring, and the constant force, frozen but for surge.
constexpr const char* kCraft = R"(name: towed box
particulars: {Lpp_m: 2.0, beam_m: 0.5, draught_m: 0.1, displacement_m3: 0.08}
mass: {mass_kg: 80, cg_from_cor_m: [0, 0, 0], radii_of_gyration_m: {kzz: 0.5}}
dofs: [surge]
forces:
  - model: term_list
    name: hull
    terms: {Xudot: -20}
  - model: hydrostatic
    name: restoring
  - model: constant_force
    name: tow
    X_N: 50
    N_Nm: 3
)";

TEST(ForceModules, ARegisteredModelIsCreatedByName) {
  EXPECT_THAT(RegisteredForceModels(), Contains("constant_force"));
  EXPECT_THAT(RegisteredForceModels(), Contains("rudder"));
  const auto module = CreateForceModule("constant_force");
  ASSERT_NE(module, nullptr);
  EXPECT_EQ(module->name(), "constant_force");
  EXPECT_EQ(CreateForceModule("no_such_model"), nullptr);
}

TEST(ForceModules, AModuleFromOutsideTheLibraryAppearsInBreakdownColumnsAndParameters) {
  const Vessel v = ParseVesselYaml(kCraft, "box.yaml");
  ASSERT_EQ(v.forces.Names(), (std::vector<std::string>{"hull", "restoring", "tow"}));
  const auto* tow = v.forces.Find<ConstantForce>("tow");
  ASSERT_NE(tow, nullptr);
  EXPECT_EQ(tow->force(kForceX), 50.0);
  EXPECT_EQ(tow->force(kMomentN), 3.0);

  // The breakdown: the module's own force, and the total holds it.
  const Dynamics dynamics(v);
  Vector12 x = Vector12::Zero();
  x(kU) = 1.0;
  const ForceBreakdown f = dynamics.Forces(x, 0.0);
  ASSERT_EQ(f.modules.size(), 3u);
  EXPECT_EQ(f.Of(v, "tow"), (Vector6() << 50.0, 0.0, 0.0, 0.0, 0.0, 3.0).finished());
  EXPECT_EQ(f.Total()(kForceX), 50.0);  // the empty term list and the springs add nothing

  // Newton in surge with the term list's added mass: udot = X / (m - Xudot).
  EXPECT_DOUBLE_EQ(dynamics.Accelerations(x, 0.0)(kSurge), 50.0 / (80.0 + 20.0));

  // The time-series columns.
  const auto columns = ForceColumnNames(v);
  EXPECT_THAT(columns, Contains("X_tow_N"));
  EXPECT_THAT(columns, Contains("N_tow_Nm"));
  EXPECT_EQ(columns.size(), 18u);

  // The named parameters: listed, read and set.
  EXPECT_THAT(VesselParameterNames(v), Contains("tow.X_N"));
  EXPECT_EQ(GetVesselParameter(v, "tow.N_Nm"), 3.0);
  Vessel pulled = v;
  SetVesselParameter(&pulled, "tow.X_N", 80.0);
  EXPECT_EQ(pulled.forces.Find<ConstantForce>("tow")->force(kForceX), 80.0);
  EXPECT_EQ(v.forces.Find<ConstantForce>("tow")->force(kForceX), 50.0);  // the copy is deep
  EXPECT_FALSE(pulled == v);
  EXPECT_DOUBLE_EQ(Dynamics(pulled).Accelerations(x, 0.0)(kSurge), 80.0 / 100.0);
}

TEST(ForceModules, AModuleFromOutsideTheLibraryRoundTripsThroughTheVesselFile) {
  const Vessel v = ParseVesselYaml(kCraft, "box.yaml");
  const std::string text = VesselToYaml(v);
  EXPECT_THAT(text, HasSubstr("model: constant_force"));
  EXPECT_THAT(text, HasSubstr("X_N: 50"));
  EXPECT_TRUE(ParseVesselYaml(text, "box.yaml") == v) << text;
}

TEST(ForceModules, CaptiveModeSeesTheModulesThatActThere) {
  const Vessel v = ParseVesselYaml(kCraft, "box.yaml");
  const Dynamics dynamics(v);
  CaptiveState imposed;
  imposed.nu(kSurge) = 1.0;
  imposed.nu_dot(kSurge) = 0.5;
  imposed.condition = {0.1, 0.0};
  const CaptiveForces c = dynamics.Captive(imposed);
  ASSERT_EQ(c.modules.size(), 3u);
  EXPECT_DOUBLE_EQ(c.modules[0](kForceX), -20.0 * 0.5);  // Xudot udot
  EXPECT_EQ(c.modules[1], Vector6::Zero());              // the simulator's springs do not act
  EXPECT_EQ(c.modules[2](kForceX), 50.0);
}

TEST(ForceModules, BadModuleEntriesAreLocatedErrors) {
  auto error_of = [](const std::string& text) {
    try {
      ParseVesselYaml(text, "box.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string craft = kCraft;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = craft;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_THAT(error_of(replace("model: constant_force", "model: constant_farce")),
              HasSubstr("box.yaml:11: col 12: forces[2].model: expected one of "));
  EXPECT_THAT(error_of(replace("model: constant_force", "model: constant_farce")), HasSubstr("did you mean 'constant_force'"));
  EXPECT_THAT(error_of(replace("X_N: 50", "X_kN: 50")), HasSubstr("box.yaml:13: col 5: forces[2].X_kN: expected one of"));
  EXPECT_THAT(error_of(replace("    name: tow\n", "    name: hull\n")), HasSubstr("forces[2].name: expected a name no other force module has"));
  EXPECT_THAT(error_of(replace("X_N: 50", "X_N: fifty")), HasSubstr("forces[2].X_N: expected a number"));
  EXPECT_THAT(error_of(craft + "hull: {terms: {Yv: 1}}\n"), HasSubstr("expected the force modules in forces: only"));
}

TEST(ForceModules, AModuleThatVanishesIsEvaluatedOnlyWhenItsForceIsAskedFor) {
  Vessel v = ParseVesselYaml(kCraft, "box.yaml");
  CountedZeroForce silent;
  silent.set_name("silent");
  CountedZeroForce counted;
  counted.set_name("counted");
  counted.says_it_vanishes = false;
  v.forces.Add(silent);
  v.forces.Add(counted);
  const auto silent_count = v.forces.Find<CountedZeroForce>("silent")->evaluations;
  const auto counted_count = v.forces.Find<CountedZeroForce>("counted")->evaluations;
  const Dynamics dynamics(v);
  EXPECT_TRUE(dynamics.LeavesOut(static_cast<std::size_t>(v.forces.IndexOf("silent"))));
  EXPECT_FALSE(dynamics.LeavesOut(static_cast<std::size_t>(v.forces.IndexOf("counted"))));
  EXPECT_TRUE(dynamics.LeavesOut(static_cast<std::size_t>(v.forces.IndexOf("restoring"))));  // no hydrostatic data
  Vector12 x = Vector12::Zero();
  x(kU) = 1.0;
  const int silent_before = *silent_count, counted_before = *counted_count;
  static_cast<void>(dynamics.Derivative(x, 0.0));
  static_cast<void>(dynamics.Accelerations(x, 0.0));
  EXPECT_EQ(*silent_count, silent_before);  // left out of the right-hand side
  EXPECT_EQ(*counted_count, counted_before + 2);
  ForceBreakdown breakdown;
  static_cast<void>(dynamics.Derivative(x, 0.0, &breakdown));
  static_cast<void>(dynamics.Forces(x, 0.0));
  CaptiveState held;
  held.nu(kSurge) = 1.0;
  held.condition = dynamics.ConditionOf(x);
  static_cast<void>(dynamics.Captive(held));
  EXPECT_EQ(*silent_count, silent_before + 3);  // evaluated for each breakdown
  EXPECT_EQ(*counted_count, counted_before + 5);
}

}  // namespace
}  // namespace libsim
