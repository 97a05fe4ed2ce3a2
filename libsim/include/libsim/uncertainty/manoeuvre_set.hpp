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

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libsim/conventions.hpp"
#include "libsim/manoeuvres.hpp"
#include "libsim/track_metrics.hpp"
#include "libsim/vessel.hpp"

namespace libsim {

/// What to run. Angles in radians, speeds in m/s at the vessel file's scale.
struct ManoeuvreRequest {
  /// turning | zigzag | spiral (direct) | reverse-spiral | pullout | disturbance | stability |
  /// imo (35 deg turning circles to both sides, or the gear's limit if smaller; 10/10 and
  /// 20/20 zig-zags with the first rudder to either side; linear stability).
  std::string kind = "turning";
  double speed = 0.0;         ///< approach speed [m/s] (> 0)
  double rudder = 0.0;        ///< rudder or nozzle angle [rad] (> 0): turning, zig-zag, pull-out, largest spiral angle
  double heading = 0.0;       ///< zig-zag switching heading deviation [rad]; 0 means the rudder angle
  int side = 1;               ///< first rudder side: +1 starboard, -1 port
  int zigzag_switches = 5;    ///< rudder reversals of a zig-zag (as planing-simulate)
  /// Initial disturbance (vessel file's scale): added sway velocity [m/s], yaw rate [rad/s],
  /// heel and trim [rad].
  double disturb_v = 0.0, disturb_r = 0.0, disturb_phi = 0.0, disturb_theta = 0.0;
  SimulationOptions options;
  /// Froude scaling of the outputs to full scale; empty: outputs at the vessel file's scale.
  std::optional<FroudeScaling> full_scale;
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

/// The manoeuvring criteria of IMO MSC.137(76), section 5.2, evaluated on the metrics of the
/// IMO set (runs named as RunManoeuvreSet names them), with the ship length `length` [m] and
/// the approach speed `speed` [m/s] at the scale of the metrics:
///   advance <= 4.5 L and tactical diameter <= 5 L (35 deg turning circles, both sides);
///   initial turning distance (10/10 zig-zag, execute to the first rudder reversal) <= 2.5 L;
///   first overshoot of the 10/10 zig-zag <= 10 deg if L/V < 10 s, 20 deg if L/V >= 30 s,
///   5 + 0.5 L/V deg in between; second overshoot <= 25 deg, 40 deg, 17.5 + 0.75 L/V deg;
///   first overshoot of the 20/20 zig-zag <= 25 deg.
/// A criterion whose metric is missing or not finite (a failed run) does not pass.
struct ImoCriterion {
  std::string name;   ///< e.g. "tactical_diameter_starboard_per_length"
  double value = 0.0; ///< NaN when the metric is missing
  double limit = 0.0;
  bool pass = false;
};
/// `metric(run, name)` returns the value, or NaN when it is missing.
std::vector<ImoCriterion> EvaluateImoCriteria(
    const std::function<double(const std::string& run, const std::string& metric)>& metric, double length,
    double speed);

/// The names of the criteria EvaluateImoCriteria returns, in its order.
std::vector<std::string> ImoCriterionNames();

}  // namespace libsim
