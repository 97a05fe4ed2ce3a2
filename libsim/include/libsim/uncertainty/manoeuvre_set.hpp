#pragma once
// One manoeuvre (or the IMO set) run on a vessel, with its metrics as named numbers: the
// interface through which the uncertainty engine (propagation.hpp) simulates every sample.
//
// The runs and their metrics carry the names of planing-simulate's metrics.json: a run is
// named as the JSON object that holds its metrics ("turning_circle", "zigzag_10_10_port",
// "straight_line_stability", ...), a metric as its key ("tactical_diameter_m",
// "overshoot_1_deg", ...). Values are at the scale of the output: Froude-scaled to full scale
// when the request says so (lengths times lambda, times and speeds times sqrt(lambda), rates
// over sqrt(lambda); angles and ratios unchanged), otherwise at the vessel file's scale.
// True/false outcomes (returns_to_straight, straight_line_stable) are kept apart as flags.
//
// A run that fails numerically (the simulation diverges, the craft capsizes, a heading is not
// reached in time) is reported as failed with the reason, and the other runs of the set still
// run: a sample of a Monte Carlo study is then counted as failed for that run, not dropped.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libsim/core/conventions.hpp"
#include "libsim/manoeuvres/imo_criteria.hpp"
#include "libsim/manoeuvres/manoeuvres.hpp"
#include "libsim/manoeuvres/track_metrics.hpp"
#include "libsim/model/vessel.hpp"

namespace libsim {

/// What to run. Angles in radians, speeds in m/s at the vessel file's scale.
struct ManoeuvreRequest {
  /// turning | zigzag | spiral (direct) | reverse-spiral | pullout | disturbance | stability |
  /// imo (35 deg turning circles to both sides from the neutral rudder, or up to the gear's
  /// stop if nearer; 10/10 and 20/20 zig-zags with the first rudder to either side; linear
  /// stability; and the IMO MSC.137(76) judgement as the run "imo_msc137_76") | set (the
  /// `parts` one after the other).
  /// The spirals' runs carry, besides the steps, `largest_rate_of_turn_degps` and
  /// `unattainable_rate_degps` (direct; spiral_metrics.hpp) and `unattainable_rate_degps`,
  /// `instability_loop_width_deg`, `instability_loop_height_degps` (reverse).
  std::string kind = "turning";
  double speed = 0.0;         ///< approach speed [m/s] (> 0)
  double rudder = 0.0;        ///< rudder or nozzle angle [rad] (> 0) from the neutral one: turning, zig-zag, pull-out; largest spiral angle
  double heading = 0.0;       ///< zig-zag switching heading deviation [rad]; 0 means the rudder angle
  int side = 1;               ///< first rudder side: +1 starboard, -1 port
  int zigzag_switches = 5;    ///< rudder reversals of a zig-zag (as planing-simulate)
  /// Initial disturbance (vessel file's scale): added sway velocity [m/s], yaw rate [rad/s],
  /// heel and trim [rad].
  double disturb_v = 0.0, disturb_r = 0.0, disturb_phi = 0.0, disturb_theta = 0.0;
  SimulationOptions options;  ///< as for a single run (approach, integrator, tolerances)
  /// Froude scaling of the outputs to full scale; empty: outputs at the vessel file's scale.
  std::optional<FroudeScaling> full_scale;
  /// Direct spiral: the rudder angles [rad] in the order run; empty means
  /// DirectSpiralRudderAngles(rudder).
  std::vector<double> spiral_rudder_angles;
  /// kind "set": these requests run one after the other and their runs are joined (their run
  /// names must differ: a turning circle, a direct and a reverse spiral, say). Each part keeps
  /// its own kind, speed and rudder; options and full_scale are taken from the set.
  std::vector<ManoeuvreRequest> parts;
};

/// One run of a manoeuvre set.
struct ManoeuvreRun {
  std::string name;                                     ///< e.g. "turning_circle_starboard"
  std::vector<std::pair<std::string, double>> metrics;  ///< output scale, names as in metrics.json
  std::vector<std::pair<std::string, bool>> flags;      ///< true/false outcomes
  /// The recorded track at the vessel file's scale (empty for runs without a time series:
  /// stability, spirals). Kept only when asked for.
  std::optional<Track> track;
  double execute_time = 0.0;       ///< [s], vessel file's scale
  bool is_turning_circle = false;  ///< the heading changes monotonically (band by heading change)
  std::string failure;             ///< empty when the run succeeded, else the reason
};

struct ManoeuvreSetResult {
  std::vector<ManoeuvreRun> runs;
  /// First run with this name, or nullptr.
  const ManoeuvreRun* Find(const std::string& name) const;
};

/// Runs the request on `vessel`. Throws InputError for a request that cannot run on this
/// vessel (unknown kind, rudder beyond the gear's limit, non-positive speed); a numerical
/// failure of one run is recorded in that run's `failure` and the set goes on.
ManoeuvreSetResult RunManoeuvreSet(const Vessel& vessel, const ManoeuvreRequest& request, bool keep_tracks);

/// The rudder angles of planing-simulate's direct spiral for a largest angle `rudder` [rad]:
/// from +rudder down to -rudder and back up in steps of rudder / 10 (41 steps).
std::vector<double> DirectSpiralRudderAngles(double rudder);
/// The commanded rates of turn of planing-simulate's reverse spiral: from +r_max to -r_max in
/// steps of r_max / 12 (25 steps), r_max [rad/s] the steady rate of the full-rudder turn.
std::vector<double> ReverseSpiralRates(double r_max);
/// The reverse spiral of planing-simulate and of the manoeuvre set: the commanded rates of
/// ReverseSpiralRates from the steady rate of a turning circle at `rudder` [rad] and `speed`
/// [m/s]. Throws NumericalError when that turn reaches no steady rate.
ReverseSpiralSpec ReverseSpiralAtFullRudder(const Vessel& vessel, double speed, double rudder,
                                            const SimulationOptions& options);
/// The initial disturbance `request` asks for (its disturb_* values), from straight running
/// at `speed` [m/s].
DisturbanceSpec RequestedDisturbance(const ManoeuvreRequest& request, double speed);

// ---------------------------------------------------------------------------------------
// The numbers of metrics.json: one list per kind of run, which planing-simulate writes and
// the uncertainty engine samples, so that the two can never name or scale a metric
// differently. Text fields (a turn's direction, how its steady turn was found, what is not
// modelled) stay with the tool.

/// The numbers and true/false outcomes of one run, in the order metrics.json lists them.
struct NamedMetrics {
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, bool>> flags;
};

/// A turning circle: approach speed, execute time, neutral and turning rudder, advance,
/// transfer, tactical diameter (also per length), times to 90 and 180 deg, distance to 10 deg,
/// the steady turn (deviation, diameter, speed, speed loss, rate of turn, drift, heel, trim,
/// sinkage) and the largest heel; metrics the vessel cannot produce (NotModelledReason) are
/// left out. Flag: steady_state_reached.
NamedMetrics TurningCircleNamedMetrics(const TurningCircleMetrics& m, const ApproachState& approach,
                                       const Vessel& vessel, const std::optional<FroudeScaling>& full_scale);
/// A zig-zag: rudder and switching heading, approach speed, execute time, neutral rudder,
/// initial turning times and distance, overshoots and check-yaw times, period.
NamedMetrics ZigZagNamedMetrics(const ZigZagMetrics& m, const ApproachState& approach, double length,
                                const std::optional<FroudeScaling>& full_scale);
/// Linear straight-line stability: the state linearised about (neutral rudder, drift, speed),
/// the largest real part, C [N^2 s^2] and C', Nomoto K and T. Flag: straight_line_stable.
NamedMetrics StabilityNamedMetrics(const StraightLineStability& st, const std::optional<FroudeScaling>& full_scale);
/// A pull-out: steady and residual rates of turn. Flag: returns_to_straight.
NamedMetrics PullOutNamedMetrics(const PullOutMetrics& m, const std::optional<FroudeScaling>& full_scale);
/// An initial disturbance: final rate of turn, sway, heel, trim change, heading change.
/// Flag: returns_to_equilibrium.
NamedMetrics DisturbanceNamedMetrics(const DisturbanceMetrics& m, const std::optional<FroudeScaling>& full_scale);

/// The IMO set's judgement as a run of the study ("imo_msc137_76"): per criterion its value
/// and its limit ("<criterion>_limit"), and L_over_V_s; flags "<criterion>_pass" and all_pass.
NamedMetrics ImoNamedMetrics(const ImoAssessment& assessment);

}  // namespace libsim
