#pragma once
// Calm-water running attitude of the strip model, and Keuning's calibration of k_a and a_BF
// (Keuning and Quadvlieg 1993 [K93], section 2.1; STRIP_THEORY.md section 3.3).
//
// The running attitude is the steady state of the craft moving straight ahead at constant speed
// U over calm water, upright: the COR's depth z and the trim theta (the 12-state's elements 2 and
// 4) and the thrust T such that the strip loads, the weight m g at the CG and the thrust balance
// in surge, heave and pitch. The body velocities are those of horizontal motion,
// u = U cos(theta), w = U sin(theta). Sway, roll and yaw balance by symmetry.

#include <array>
#include <string>

#include "libsim/strip/hull_sections.hpp"
#include "libsim/strip/strip_model.hpp"

namespace libsim::strip {

/// Where and how the thrust (or a towing force) acts.
struct PropulsionLine {
  /// Point of application, body axes from the COR [m].
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// true: the force stays horizontal in the earth frame (a towing-tank carriage pulling at
  /// `point`); false: it acts along the body at `angle` [rad] above the body x axis (a shaft).
  bool horizontal = false;
  double angle = 0.0;
};

/// The towing arrangement of Fridsma's (1969) and K93's tests: horizontal, through the CG.
PropulsionLine TowedAtCentreOfGravity(const StripModel& model, const Loading& loading);

struct EquilibriumOptions {
  /// Converged when every residual is below tolerance * m g (force) and tolerance * m g L
  /// (moment), L the hull length.
  double tolerance = 1e-10;
  int max_iterations = 100;
  /// Trim [rad] of the first Newton iterate at speed (the draught starts from the hydrostatic one).
  double initial_trim = 0.07;
};

/// The result of an equilibrium search. Not converging is a result (`converged` false and
/// `message` says why), not an exception.
struct RunningAttitude {
  bool converged = false;
  std::string message;
  int iterations = 0;
  double speed = 0.0;         ///< U [m/s]
  double heave = 0.0;         ///< state z: COR depth below its design-draught position [m]
  double trim = 0.0;          ///< theta [rad], bow up
  double thrust = 0.0;        ///< [N] along the propulsion line
  /// Depth of the CG below the calm surface [m] (positive down); the sinkage is this minus its
  /// value at rest.
  double cg_depth = 0.0;
  double draught_at_transom = 0.0;  ///< keel depth below the calm surface at the transom [m]
  double residual = 0.0;      ///< the largest scaled residual (see EquilibriumOptions::tolerance)
  Vector12 state = Vector12::Zero();
  StripLoads loads;           ///< the strip loads at the attitude
  /// Lift split: minus the body-z parts of the momentum + cross-flow loads and of the buoyancy [N].
  double dynamic_lift = 0.0;
  double buoyancy_lift = 0.0;
};

/// The state of the craft at depth z [m] and trim theta [rad] moving horizontally at `speed`.
Vector12 StraightRunningState(double speed, double heave, double trim);

/// Steady running attitude at `speed` [m/s] > 0 (damped Newton on heave and trim with the thrust
/// eliminated through the surge balance; the first iterate starts from the hydrostatic draught
/// and `initial_trim`, and a failed search is retried by continuation in speed from rest).
RunningAttitude SolveRunningAttitude(const StripModel& model, const Loading& loading, double speed,
                                     const PropulsionLine& propulsion, const EquilibriumOptions& options = {});

/// The floating position at rest (speed 0, no thrust needed when a_BF = 1).
RunningAttitude SolveRestingAttitude(const StripModel& model, const Loading& loading,
                                     const EquilibriumOptions& options = {});

/// Running sinkage of the CG [m] (positive down) and trim [rad] at speed relative to rest.
struct SinkageAndTrim {
  double sinkage = 0.0;
  double trim = 0.0;
};
SinkageAndTrim RunningSinkageAndTrim(const RunningAttitude& at_speed, const RunningAttitude& at_rest);

/// k_a and a_BF of Keuning's Delft parents (K93 Table 1, C_Dc = 1.33): 12.5 deg deadrise
/// (model 251) a_BF 1.2658, k_a 0.6239; 25 deg (276) 0.8473, 0.7206; 30 deg (277) 0.8526, 0.6395.
struct StripCoefficients {
  double added_mass = 1.0;  ///< k_a
  double buoyancy = 1.0;    ///< a_BF
};
/// The parents' values interpolated linearly in midship deadrise [rad], held constant outside
/// 12.5-30 deg (K93 interpolates its attitude polynomials between the three series the same way;
/// the coefficients themselves are given only for the parents).
StripCoefficients KeuningParentCoefficients(double midship_deadrise);

/// Keuning's calibration (K93 section 2.1): the k_a and a_BF with which the strip model holds the
/// measured running attitude in equilibrium. At fixed attitude the loads are linear in k_a (added
/// mass) and a_BF (buoyancy), and the thrust enters linearly, so the surge, heave and pitch
/// balances are a 3 x 3 linear system in (k_a, a_BF, T).
struct KeuningCalibration {
  bool solved = false;
  std::string message;
  StripCoefficients coefficients;
  double thrust = 0.0;     ///< [N]
  double residual = 0.0;   ///< largest scaled residual of the balance at the solution
};
/// `sinkage` [m] of the CG relative to rest (positive down) and `trim` [rad] as measured at
/// `speed`; rest is the hydrostatic floating position (a_BF = 1, as in the tank).
KeuningCalibration CalibrateKeuning(const StripModel& model, const Loading& loading, double speed,
                                    double sinkage, double trim, const PropulsionLine& propulsion);

/// Generalized force of the weight m g at the CG and of the thrust T on `propulsion`, body axes
/// at the COR, at `state` [N, N m].
Vector6 WeightAndThrust(const StripModel& model, const Loading& loading, const PropulsionLine& propulsion,
                        double thrust, const Vector12& state, double gravity);

}  // namespace libsim::strip
