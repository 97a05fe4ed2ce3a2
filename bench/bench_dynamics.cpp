// Cost of one right-hand-side evaluation of the 6-DOF equations of motion (dynamics.hpp),
// and of its parts, on a turning state (non-zero v, r and phi):
//
//   Dynamics::Derivative   = Dynamics::Accelerations + kinematics (R_nb, T(Theta))
//   Dynamics::Accelerations = Dynamics::Forces + Dynamics::MassMatrix + rigid-body Coriolis
//                            + LU solve on the active dofs
//   Dynamics::Forces       = HydroModel::Forces (+ HydroModel::AddedMass for mmg_surge_sway)
//                            + restoring + damping + rudders + propulsion
//   Dynamics::MassMatrix   = rigid-body mass + HydroModel::AddedMass
//
// for two vessels:
//   kvlcc2_mmg          vessels/kvlcc2_mmg.yaml, the MMG tanker model (L = 7 m), surge, sway
//                       and yaw active (the reduced-dof solve path), propeller rate set for
//                       the service speed as a manoeuvre does;
//   planing_test_craft  tests/data/vessels/planing_test_craft.yaml, all six dofs active (the
//                       6 x 6 LU path), a propeller at its file rate (1800 rpm), a rudder and
//                       a waterjet at its file thrust.
// Each benchmark reports items/s, one item being one call.
//
// Dynamics keeps the LU factorization of the last mass matrix it solved, and its inverse once
// the same matrix comes twice in a row (Dynamics::Solve). A simulation pays that path only
// where the mass matrix does not change from one evaluation to the next (KVLCC2: constant
// acceleration coefficients); the planing test craft's changes with the speed (a dU^2 basis on
// Yvdot), so every step of an integration factorizes it again. Derivative and Accelerations
// are therefore measured along a sequence of kSequenceLength nearby states (speed, drift, yaw
// rate and heel perturbed by parts in 10^4), one per call, as an integration's stages visit
// them; the `_one_state` variants repeat a single state and show the reuse path alone.
// The rudder angle stays at its value along the sequence, as in a turning circle or a spiral
// point, where the steering gear holds its angle; Dynamics keeps the sine and cosine of an
// unchanged angle (ForceContext::SteeringSineCosine). BM_DynamicsDerivativeMovingRudder
// changes the angle at every call as well, as while the gear turns in a zig-zag, and shows
// the cost when that cache misses.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "libsim/core/conventions.hpp"
#include "libsim/dynamics/dynamics.hpp"
#include "libsim/io/vessel_io.hpp"

namespace {

using libsim::DegToRad;
using libsim::Vector12;

enum class VesselCase { kKvlcc2Mmg, kPlaningTestCraft };

// A vessel, its dynamics workspace and a turning state, built once per process.
inline constexpr int kSequenceLength = 16;

struct Case {
  libsim::Vessel vessel;
  std::unique_ptr<libsim::Dynamics> dynamics;
  Vector12 state = Vector12::Zero();
  double delta = 0.0;  // [rad]
  /// States near `state`, visited one per call (see the file comment).
  std::array<Vector12, kSequenceLength> sequence;
  /// Rudder angles near `delta` [rad], one per state of the sequence (the moving-rudder case).
  std::array<double, kSequenceLength> moving_delta{};
};

// The turning state: straight running at the service speed U (design draught, equilibrium
// trim), then a drift angle beta = 10 deg (v < 0, as in a starboard turn), a yaw rate
// r = 0.4 U / L, 3 deg of heel and a rudder of 20 deg (inside both vessels' gear limits).
// This lies between straight running and the KVLCC2's steady 35 deg turn (beta about 19 deg,
// r about 0.33 U / L at the approach speed U). The cost of an evaluation does not depend on
// the values, only on the branches they take: non-zero speed, drift and rate, and positive
// propeller advance, so that every branch of the hull, rudder and propeller models runs.
Case MakeCase(const std::string& relative_path) {
  Case c;
  c.vessel = libsim::LoadVesselFile(std::string(PLANING_SOURCE_DIR) + "/" + relative_path);
  c.dynamics = std::make_unique<libsim::Dynamics>(c.vessel);
  const double U = c.vessel.particulars.service_speed;
  const double L = c.vessel.particulars.length;
  c.dynamics->SetPropulsion(c.dynamics->PropulsionForApproachSpeed(U));
  const double beta = DegToRad(10.0);
  c.state = c.dynamics->StraightRunningState(U);
  c.state(libsim::kPhi) = DegToRad(3.0);
  c.state(libsim::kU) = U * std::cos(beta);
  c.state(libsim::kV) = -U * std::sin(beta);
  c.state(libsim::kR) = 0.4 * U / L;
  c.delta = DegToRad(20.0);
  for (int k = 0; k < kSequenceLength; ++k) {
    // Relative steps of 1e-4, about what a stage of a step of L/U/20 changes in a turn.
    const double step = 1e-4 * (k + 1);
    Vector12& x = c.sequence[static_cast<std::size_t>(k)];
    x = c.state;
    x(libsim::kU) *= 1.0 - step;
    x(libsim::kV) *= 1.0 + step;
    x(libsim::kR) *= 1.0 + 2.0 * step;
    x(libsim::kPhi) *= 1.0 + step;
    c.moving_delta[static_cast<std::size_t>(k)] = c.delta * (1.0 + step);
  }
  return c;
}

const Case& GetCase(VesselCase which) {
  // Separate statics, so that one vessel failing to load does not take the other down.
  if (which == VesselCase::kKvlcc2Mmg) {
    static const Case kvlcc2 = MakeCase("vessels/kvlcc2_mmg.yaml");
    return kvlcc2;
  }
  static const Case planing = MakeCase("tests/data/vessels/planing_test_craft.yaml");
  return planing;
}

// Loads the case, or marks the benchmark as failed with the loader's message.
const Case* CaseOrSkip(benchmark::State& state, VesselCase which) {
  try {
    const Case& c = GetCase(which);
    const Vector12 dx = c.dynamics->Derivative(c.state, c.delta);
    if (!dx.allFinite()) {
      state.SkipWithError("Derivative is not finite at the turning state");
      return nullptr;
    }
    return &c;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

void BM_DynamicsDerivative(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->dynamics->Derivative(c->sequence[k], c->delta));
    k = (k + 1) % c->sequence.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DynamicsDerivativeMovingRudder(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->dynamics->Derivative(c->sequence[k], c->moving_delta[k]));
    k = (k + 1) % c->sequence.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DynamicsDerivativeOneState(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->dynamics->Derivative(c->state, c->delta));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DynamicsAccelerations(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->dynamics->Accelerations(c->sequence[k], c->delta));
    k = (k + 1) % c->sequence.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DynamicsForces(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->dynamics->Forces(c->state, c->delta));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DynamicsMassMatrix(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->dynamics->MassMatrix(c->state, c->delta));
  }
  state.SetItemsProcessed(state.iterations());
}

// The motion and condition exactly as Dynamics::Forces builds them from the state.
libsim::HydroMotion MotionOf(const Case& c) {
  libsim::HydroMotion motion;
  motion.nu = c.state.tail<6>();
  motion.delta = c.delta;
  motion.phi = c.state(libsim::kPhi);
  return motion;
}

void BM_HydroModelForces(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  const libsim::HydroMotion motion = MotionOf(*c);
  const libsim::HydroCondition condition = c->dynamics->ConditionOf(c->state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->vessel.Hull().Forces(motion, condition));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_HydroModelAddedMass(benchmark::State& state, VesselCase which) {
  const Case* c = CaseOrSkip(state, which);
  if (c == nullptr) return;
  const libsim::HydroMotion motion = MotionOf(*c);
  const libsim::HydroCondition condition = c->dynamics->ConditionOf(c->state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->vessel.Hull().AddedMass(motion, condition));
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_DynamicsDerivative, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_DynamicsDerivative, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_DynamicsDerivativeMovingRudder, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_DynamicsDerivativeMovingRudder, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_DynamicsDerivativeOneState, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_DynamicsDerivativeOneState, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_DynamicsAccelerations, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_DynamicsAccelerations, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_DynamicsForces, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_DynamicsForces, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_DynamicsMassMatrix, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_DynamicsMassMatrix, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_HydroModelForces, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_HydroModelForces, planing_test_craft, VesselCase::kPlaningTestCraft);
BENCHMARK_CAPTURE(BM_HydroModelAddedMass, kvlcc2_mmg, VesselCase::kKvlcc2Mmg);
BENCHMARK_CAPTURE(BM_HydroModelAddedMass, planing_test_craft, VesselCase::kPlaningTestCraft);

BENCHMARK_MAIN();
