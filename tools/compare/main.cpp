// planing-compare: a simulated manoeuvre against a measured trial (a track or a summary), with
// Froude scaling of the model; writes a table of metrics with differences and ratios
// (comparison.md, comparison.json) and an SVG overlay. Parsing, calling libsim, reporting.
#include <boost/program_options.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "common/exit_codes.hpp"
#include "common/options.hpp"
#include "common/output_folder.hpp"
#include "libsim/calibration.hpp"
#include "libsim/conventions.hpp"
#include "libsim/errors.hpp"
#include "libsim/manoeuvres.hpp"
#include "libsim/svg_plot.hpp"
#include "libsim/table_io.hpp"
#include "libsim/trial_io.hpp"
#include "libsim/vessel_io.hpp"
#include "libsim/vessel_parameters.hpp"

namespace po = boost::program_options;
namespace tools = planing::tools;
using nlohmann::json;
using namespace libsim;

namespace {

constexpr const char* kTool = "planing-compare";

// Accepted flag values (exit 2 outside them): a full-scale ship 1 to 1000 times the model,
// water from fresh to the densest brines, a zig-zag heading as in a manoeuvre file, an
// uncertainty that is a fraction of the value.
const tools::Range kScaleRange{1.0, 1000.0};
const tools::Range kWaterDensityRange{900.0, 1300.0};
const tools::Range kHeadingRange{0.0, 180.0, true, true};
const tools::Range kUncertaintyPercentRange{0.0, 100.0, true, false};
// A trial summary's ship length and the length compared with it name the same ship: they may
// differ by the rounding of a published length (three significant digits, 0.5 %), not more.
constexpr double kShipLengthAgreement = 0.01;

struct Row {
  std::string name;
  double simulated = std::nan(""), measured = std::nan(""), uncertainty = std::nan("");
  std::string status;  ///< empty when compared; otherwise why the simulation has no value
};

// The sign convention of every angle in the outputs.
const char* kSignConvention =
    "rudder and nozzle angles > 0 turn the craft to starboard and heading changes > 0 are to starboard (a file "
    "recorded with another convention, such as MARIN's port-positive rudder, is converted on reading); rudder "
    "angles are relative to the neutral rudder of the approach unless called absolute";

// How one side (trial or simulation) ran the manoeuvre.
struct RunFacts {
  std::optional<double> execute_time;       // [s] at the side's own scale
  std::optional<double> neutral_rudder;     // [rad]
  std::optional<double> rudder;             // [rad] from the neutral, signed
  std::optional<double> switching_heading;  // [rad]
  std::optional<double> approach_speed;     // [m/s] full scale
  std::string note;
};

json FactsJson(const RunFacts& f) {
  json j;
  if (f.execute_time) j["execute_time_s"] = *f.execute_time;
  if (f.neutral_rudder) j["neutral_rudder_deg"] = RadToDeg(*f.neutral_rudder);
  if (f.rudder) j["rudder_from_neutral_deg"] = RadToDeg(*f.rudder);
  if (f.switching_heading) j["switching_heading_deg"] = RadToDeg(*f.switching_heading);
  if (f.approach_speed) j["approach_speed_kn"] = MetresPerSecondToKnots(*f.approach_speed);
  if (!f.note.empty()) j["note"] = f.note;
  return j;
}

std::string FactsText(const RunFacts& f) {
  std::ostringstream s;
  s.precision(4);
  const char* sep = "";
  auto item = [&](const std::string& text) {
    s << sep << text;
    sep = ", ";
  };
  char buf[96];
  if (f.approach_speed) { std::snprintf(buf, sizeof buf, "approach %.2f kn", MetresPerSecondToKnots(*f.approach_speed)); item(buf); }
  if (f.execute_time) { std::snprintf(buf, sizeof buf, "execute at t = %.2f s", *f.execute_time); item(buf); }
  if (f.neutral_rudder) { std::snprintf(buf, sizeof buf, "neutral rudder %+.2f deg", RadToDeg(*f.neutral_rudder)); item(buf); }
  if (f.rudder) { std::snprintf(buf, sizeof buf, "rudder %+.2f deg from neutral", RadToDeg(*f.rudder)); item(buf); }
  if (f.switching_heading) { std::snprintf(buf, sizeof buf, "switching heading %.1f deg", RadToDeg(*f.switching_heading)); item(buf); }
  if (!f.note.empty()) item(f.note);
  return s.str();
}

// Track in the original-course frame: origin at the execute, original course along +x'.
void CourseFrame(const Track& tr, double t_execute, double length_scale, std::vector<double>* ahead,
                 std::vector<double>* across) {
  const double psi0 = InterpolateAt(tr.t, tr.psi, t_execute);
  const double x0 = InterpolateAt(tr.t, tr.x, t_execute), y0 = InterpolateAt(tr.t, tr.y, t_execute);
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double dx = tr.x[i] - x0, dy = tr.y[i] - y0;
    ahead->push_back(length_scale * (std::cos(psi0) * dx + std::sin(psi0) * dy));
    across->push_back(length_scale * (-std::sin(psi0) * dx + std::cos(psi0) * dy));
  }
}

}  // namespace

int main(int argc, char** argv) {
  tools::InstallInterruptHandling(kTool);
  try {
    tools::CommonOptions common;
    std::string vessel_path, summary_path, track_path, format, manoeuvre, output;
    std::vector<std::string> calibrate;
    double track_uncertainty_percent = 2.0;
    double full_length = 0.0, rho_full = 1025.0, heading_deg = 0.0;
    po::options_description opts(
        "planing-compare: a simulated manoeuvre against a full-scale (or model) trial.\n"
        "The trial is a summary (--trial-summary, YAML with metric values and uncertainties) or a\n"
        "track (--trial-track, CSV with units in the column names, or --format marin for the\n"
        "SIMMAN/MARIN free-running files). The simulation repeats the trial's speed and rudder;\n"
        "with --full-scale-length-m the vessel file is a model, Froude-scaled to that length.\n\nOptions");
    opts.add_options()("help,h", "this text")("vessel", po::value(&vessel_path), "vessel YAML file (required)")(
        "trial-summary", po::value(&summary_path), "trial summary YAML")(
        "trial-track", po::value(&track_path), "measured track")(
        "format", po::value(&format)->default_value("csv"), "track format: csv | marin")(
        "manoeuvre", po::value(&manoeuvre)->default_value("turning"), "for a track: turning | zigzag")(
        "heading-deg", po::value(&heading_deg), "zig-zag switching heading (default: the rudder angle)")(
        "full-scale-length-m", po::value(&full_length), "Froude-scale the model to this length")(
        "full-scale-rho-kgpm3", po::value(&rho_full)->default_value(1025.0), "full-scale water density")(
        "calibrate", po::value(&calibrate)->composing(),
        "NAME=LOWER:UPPER (repeatable): calibrate this vessel parameter within the bounds against the trial's "
        "metrics with NLopt (BOBYQA); at most as many parameters as metrics")(
        "track-uncertainty-percent", po::value(&track_uncertainty_percent)->default_value(2.0),
        "uncertainty given to a measured track's metrics for the calibration [% of each value]")(
        "output", po::value(&output)->default_value("output/compare"), "output folder");
    tools::AddCommonOptions(opts, &common);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
    if (vm.count("help") || argc == 1) {
      std::cout << opts << "\n" << tools::ExitCodeHelp();
      return 0;
    }
    tools::ApplyCommonOptions(common);
    if (vessel_path.empty()) throw InputError("--vessel: expected a vessel file, got none");
    if (summary_path.empty() == track_path.empty()) {
      throw InputError("--trial-summary / --trial-track: expected exactly one of them, got " +
                       std::string(summary_path.empty() ? "neither" : "both"));
    }
    tools::CheckInputFile("--vessel", vessel_path);
    if (!summary_path.empty()) tools::CheckInputFile("--trial-summary", summary_path);
    if (!track_path.empty()) tools::CheckInputFile("--trial-track", track_path);
    if (vm.count("heading-deg")) tools::CheckRange("--heading-deg", heading_deg, kHeadingRange, "a switching heading", "deg");
    if (vm.count("full-scale-rho-kgpm3")) {
      tools::CheckRange("--full-scale-rho-kgpm3", rho_full, kWaterDensityRange, "a water density", "kg/m^3");
    }
    tools::CheckRange("--track-uncertainty-percent", track_uncertainty_percent, kUncertaintyPercentRange,
                      "an uncertainty", "% of each metric");
    const Vessel vessel = LoadVesselFile(vessel_path);
    std::optional<FroudeScaling> scaling;
    if (vm.count("full-scale-length-m")) {
      const double L_model = vessel.particulars.length;
      tools::CheckRange("--full-scale-length-m", full_length, {kScaleRange.lower * L_model, kScaleRange.upper * L_model},
                        "a full-scale length", "m", "1 to 1000 times the vessel file's " + tools::FormatValue(L_model) + " m");
      scaling.emplace(full_length / vessel.particulars.length, vessel.particulars.rho, rho_full);
    }
    const double ls = scaling ? scaling->scale() : 1.0, ts = std::sqrt(ls);

    // The trial: its manoeuvre, speed, rudder and metrics.
    std::vector<Row> rows;
    std::string kind, trial_name;
    double speed = 0.0, rudder = 0.0, heading = 0.0;
    std::optional<Track> measured_track;
    double measured_execute = 0.0;
    RunFacts trial_facts, sim_facts;
    std::vector<std::pair<std::string, double>> measured;
    std::map<std::string, double> uncertainty;
    if (!summary_path.empty()) {
      const TrialSummary s = ReadTrialSummary(summary_path);
      // The trial's ship is the ship compared: its length, or the vessel file's when unscaled.
      const double compared = scaling ? full_length : vessel.particulars.length;
      if (std::abs(s.ship_length - compared) > kShipLengthAgreement * s.ship_length) {
        throw InputError(summary_path + ": ship.Lpp_m: expected the length of the ship compared, " +
                         tools::FormatValue(compared) + " m (" +
                         (scaling ? "--full-scale-length-m" : "the vessel file's Lpp_m; give --full-scale-length-m for a model") +
                         ", within 1 %), got " + tools::FormatValue(s.ship_length) + " m");
      }
      trial_name = s.name;
      kind = s.manoeuvre;
      speed = s.speed;
      rudder = s.rudder;
      heading = s.heading;
      trial_facts.rudder = rudder;
      trial_facts.approach_speed = speed;
      if (kind == "zigzag") trial_facts.switching_heading = heading;
      trial_facts.note = "summary: no time series; the rudder angle is taken as given from the neutral";
      for (const auto& m : s.metrics) {
        measured.push_back({m.name, m.value});
        uncertainty[m.name] = m.uncertainty;
      }
    } else {
      kind = manoeuvre;
      trial_name = track_path;
      if (format != "csv" && format != "marin") throw InputError("--format: expected csv or marin, got '" + format + "'");
      measured_track = format == "marin" ? ReadMarinFreeRunning(track_path) : ReadTrackCsv(track_path);
      const auto execute = DetectExecute(*measured_track, DegToRad(0.5));
      measured_execute = execute.time;
      speed = std::hypot(InterpolateAt(measured_track->t, measured_track->u, execute.time),
                         InterpolateAt(measured_track->t, measured_track->v, execute.time));
      trial_facts.execute_time = execute.time;
      trial_facts.neutral_rudder = execute.neutral_delta;
      trial_facts.approach_speed = speed;
      if (kind == "turning") {
        const auto m = AnalyseTurningCircle(*measured_track, execute.time);
        // The simulation repeats the trial's rudder from its neutral angle (commanded angles
        // are relative to the neutral rudder on both sides).
        rudder = m.rudder;
        trial_facts.rudder = m.rudder;
        trial_facts.note = m.steady_note;
        measured = TurningMetricValues(m, 1.0, 1.0);
      } else if (kind == "zigzag") {
        RequireZigZagTrack(*measured_track, execute.time, track_path);
        // The rudder: the mean of the held rudder angles from the neutral one over the half
        // cycles (the simulation alternates one angle about its neutral rudder, while a trial's
        // excursions from its neutral differ from side to side by the neutral offset). The
        // switching heading: given, or the zig-zag's nominal angle (an x/x test switches at its
        // rudder angle), the mean absolute held rudder rounded to a whole degree. A first
        // analysis at that nominal angle (or the given heading) finds the half cycles.
        const double given = DegToRad(vm.count("heading-deg") ? heading_deg : 0.0);
        auto held_means = [](const ZigZagMetrics& z) {
          double relative = 0.0, absolute = 0.0;
          for (double d : z.held_rudder) {
            relative += std::abs(d);
            absolute += std::abs(d + z.neutral_rudder);
          }
          const double n = static_cast<double>(std::max<std::size_t>(z.held_rudder.size(), 1));
          return std::pair{relative / n, absolute / n};
        };
        const auto probe = AnalyseZigZag(*measured_track, execute.time, given > 0.0 ? given : DegToRad(10.0));
        const double nominal = DegToRad(std::round(RadToDeg(held_means(probe).second)));
        heading = given > 0.0 ? given : nominal;
        if (!(heading > 0.0)) throw InputError(trial_name + ": the zig-zag's rudder reads less than 0.5 deg; give --heading-deg");
        const auto m = AnalyseZigZag(*measured_track, execute.time, heading);
        const auto [relative, absolute] = held_means(m);
        rudder = m.first_side * relative;
        trial_facts.rudder = rudder;
        trial_facts.switching_heading = heading;
        char note[400];
        std::snprintf(note, sizeof note,
                      "switching heading %s; held rudder %.2f deg from neutral (%.2f deg absolute) on average over %zu half "
                      "cycles; extrema %s",
                      given > 0.0 ? "given" : "the nominal angle (mean absolute held rudder, rounded)", RadToDeg(relative),
                      RadToDeg(absolute), m.held_rudder.size(), m.extremum_method.c_str());
        trial_facts.note = note;
        measured = ZigZagMetricValues(m, 1.0);
      } else {
        throw InputError("--manoeuvre: expected turning or zigzag, got '" + kind + "'");
      }
    }
    const double model_speed = scaling ? scaling->SpeedToModel(speed) : speed;
    // The calibration's parameters, each checked at its bounds, before any simulation.
    std::vector<CalibrationParameter> parameters;
    for (const auto& item : calibrate) {
      const std::size_t eq = item.find('='), colon = item.find(':', eq == std::string::npos ? 0 : eq);
      if (eq == std::string::npos || colon == std::string::npos) {
        throw InputError("--calibrate: expected NAME=LOWER:UPPER, got " + QuoteForMessage(item));
      }
      CalibrationParameter p;
      p.name = item.substr(0, eq);
      const auto lower = ParseFiniteNumber(item.substr(eq + 1, colon - eq - 1));
      const auto upper = ParseFiniteNumber(item.substr(colon + 1));
      if (!lower || !upper || !(*lower < *upper)) {
        throw InputError("--calibrate: expected NAME=LOWER:UPPER with finite numbers LOWER < UPPER, got " + QuoteForMessage(item));
      }
      p.lower = *lower;
      p.upper = *upper;
      for (const auto& other : parameters) {
        if (other.name == p.name) throw InputError("--calibrate: expected each parameter once, got " + QuoteForMessage(p.name) + " twice");
      }
      p.initial = std::min(std::max(GetVesselParameter(vessel, p.name), p.lower), p.upper);
      Vessel probe = vessel;
      SetVesselParameter(&probe, p.name, p.lower);
      SetVesselParameter(&probe, p.name, p.upper);
      parameters.push_back(p);
    }
    tools::OutputFolder folder(output, kTool, {"--output", common.overwrite, {vessel_path, summary_path, track_path}});
    tools::Progress("planing-compare: %s at %.2f kn, rudder %+.1f deg", kind.c_str(), MetresPerSecondToKnots(speed),
                    RadToDeg(rudder));

    // The simulation, from the model's trimmed approach; a rudder from the neutral angle that
    // the model's gear cannot reach is limited to its stop, and that is said in the terms of
    // angles from the neutral rudder on both sides.
    const ApproachState approach = SolveApproach(vessel, model_speed);
    const double reach = vessel.steering.max_angle - (rudder > 0 ? approach.neutral_delta : -approach.neutral_delta);
    if (std::abs(rudder) > reach) {
      char note[240];
      std::snprintf(note, sizeof note,
                    "the trial's rudder %+.2f deg from its neutral is beyond the model's reach of %.2f deg from its neutral "
                    "(%+.2f deg; gear limit %.2f deg): simulated at %+.2f deg", RadToDeg(rudder), RadToDeg(reach),
                    RadToDeg(approach.neutral_delta), RadToDeg(vessel.steering.max_angle), RadToDeg(std::copysign(reach, rudder)));
      std::fprintf(stderr, "planing-compare: %s\n", note);
      sim_facts.note = note;
      rudder = std::copysign(reach, rudder);
    }
    SimulationRecord record;
    std::vector<std::pair<std::string, double>> simulated;
    try {
      if (kind == "turning") {
        const auto r = SimulateTurningCircle(vessel, {model_speed, rudder, 0.0});
        simulated = TurningMetricValues(r.metrics, ls, ts);
        record = r.record;
        sim_facts.note += std::string(sim_facts.note.empty() ? "" : "; ") + "steady turn: " +
                          SteadyTurnMethodName(r.metrics.steady_method) + " (" + r.metrics.steady_note + ")";
      } else {
        ZigZagSpec spec{model_speed, std::abs(rudder), heading, rudder > 0 ? 1 : -1, 5};
        const auto r = SimulateZigZag(vessel, spec);
        simulated = ZigZagMetricValues(r.metrics, ts);
        record = r.record;
        sim_facts.switching_heading = heading;
        sim_facts.note += std::string(sim_facts.note.empty() ? "" : "; ") + "extrema " + r.metrics.extremum_method;
      }
    } catch (const NumericalError& e) {
      throw NumericalError("the simulation of the trial's " + kind + ": " + e.what());
    }
    sim_facts.execute_time = record.execute_time * ts;
    sim_facts.neutral_rudder = record.approach.neutral_delta;
    sim_facts.rudder = rudder;
    sim_facts.approach_speed = scaling ? scaling->SpeedToFull(record.approach.speed) : record.approach.speed;
    for (const auto& [name, value] : measured) {
      Row row;
      row.name = name;
      row.measured = value;
      if (uncertainty.count(name)) row.uncertainty = uncertainty[name];
      for (const auto& [sname, svalue] : simulated) if (sname == name) row.simulated = svalue;
      if (!std::isfinite(row.simulated)) {
        const std::string reason = NotModelledReason(vessel, name);
        row.status = reason.empty() ? "not produced by the simulation" : "not modelled (" + reason + ")";
      }
      rows.push_back(row);
    }

    // Outputs.
    auto out = [&](const std::string& f) { return folder.Path(f); };
    json j;
    j["vessel"] = vessel.name;
    j["trial"] = trial_name;
    j["manoeuvre"] = kind;
    j["speed_kn"] = MetresPerSecondToKnots(speed);
    j["rudder_from_neutral_deg"] = RadToDeg(rudder);
    j["scale"] = ls;
    j["sign_convention"] = kSignConvention;
    j["trial_run"] = FactsJson(trial_facts);
    j["simulated_run"] = FactsJson(sim_facts);
    std::ostringstream md;
    md << "# " << vessel.name << " against " << trial_name << "\n\n" << kind << " at "
       << MetresPerSecondToKnots(speed) << " kn, rudder " << RadToDeg(rudder) << " deg from the neutral rudder; model scale 1:"
       << ls << ".\n\n"
       << "Sign convention: " << kSignConvention << ".\n\n"
       << "- Trial: " << FactsText(trial_facts) << ".\n"
       << "- Simulation (full scale): " << FactsText(sim_facts) << ".\n\n"
       << "| metric | simulated | measured | uncertainty | difference | ratio |\n|---|---|---|---|---|---|\n";
    json table = json::array();
    for (const auto& r : rows) {
      const double diff = r.simulated - r.measured, ratio = r.simulated / r.measured;
      json row = {{"metric", r.name}, {"measured", r.measured}};
      if (r.status.empty()) {
        row["simulated"] = r.simulated;
      } else {
        row["simulated"] = nullptr;
        row["status"] = r.status;
      }
      if (std::isfinite(r.uncertainty)) row["uncertainty"] = r.uncertainty;
      if (std::isfinite(diff)) {
        row["difference"] = diff;
        row["ratio"] = ratio;
        if (std::isfinite(r.uncertainty) && r.uncertainty > 0) row["difference_in_uncertainties"] = diff / r.uncertainty;
      }
      table.push_back(row);
      char line[320];
      const std::string u = std::isfinite(r.uncertainty) ? std::to_string(r.uncertainty).substr(0, 6) : "-";
      if (r.status.empty()) {
        std::snprintf(line, sizeof line, "| %s | %.4g | %.4g | %s | %+.4g | %.3f |\n", r.name.c_str(), r.simulated, r.measured,
                      u.c_str(), diff, ratio);
      } else {
        std::snprintf(line, sizeof line, "| %s | %s | %.4g | %s | - | - |\n", r.name.c_str(), r.status.c_str(), r.measured, u.c_str());
      }
      md << line;
    }
    j["metrics"] = table;

    // Calibration of named parameters against the trial metrics.
    if (!parameters.empty()) {
      std::vector<CalibrationTarget> targets;
      for (const auto& r : rows) {
        if (!std::isfinite(r.simulated)) continue;
        const double u = std::isfinite(r.uncertainty) ? r.uncertainty : 0.01 * track_uncertainty_percent * std::abs(r.measured);
        targets.push_back({r.name, r.measured, u});
      }
      CalibrationManoeuvre cm;
      cm.kind = kind;
      cm.speed = speed;
      cm.rudder = rudder;
      cm.heading = heading;
      cm.scale = ls;
      tools::Progress("planing-compare: calibrating %zu parameter(s) against %zu metric(s)", parameters.size(), targets.size());
      const CalibrationResult c = Calibrate(vessel, parameters, targets, cm);
      if (c.failed_evaluations > 0) {
        std::fprintf(stderr, "planing-compare: warning: %d of %d calibration simulations failed and were scored as failures; the first: %s\n",
                     c.failed_evaluations, c.evaluations, c.first_failure.c_str());
      }
      json cj;
      cj["termination"] = c.termination;
      cj["simulations"] = c.evaluations;
      cj["failed_simulations"] = c.failed_evaluations;
      if (!c.first_failure.empty()) cj["first_failure"] = c.first_failure;
      cj["mismatch_chi_square"] = c.mismatch;
      md << "\n## Calibration (NLopt BOBYQA, " << c.evaluations << " simulations: " << c.termination << ")\n\n"
         << (c.failed_evaluations > 0 ? std::to_string(c.failed_evaluations) +
                                             " of the simulations failed (diverged or did not turn) and were scored as "
                                             "failures; the first: " + c.first_failure + "\n\n"
                                       : std::string())
         << "| parameter | start | calibrated | bounds |\n|---|---|---|---|\n";
      for (std::size_t k = 0; k < parameters.size(); ++k) {
        cj["parameters"].push_back({{"name", parameters[k].name}, {"start", parameters[k].initial}, {"calibrated", c.values[k]},
                                    {"lower", parameters[k].lower}, {"upper", parameters[k].upper}});
        md << "| " << parameters[k].name << " | " << parameters[k].initial << " | " << c.values[k] << " | ["
           << parameters[k].lower << ", " << parameters[k].upper << "] |\n";
        if (std::abs(c.values[k] - parameters[k].lower) < 1e-3 * (parameters[k].upper - parameters[k].lower) ||
            std::abs(c.values[k] - parameters[k].upper) < 1e-3 * (parameters[k].upper - parameters[k].lower)) {
          md << "\n**" << parameters[k].name << " ended on a bound**: the trial asks for more than the range allows.\n\n";
        }
      }
      md << "\n| metric | measured | calibrated simulation | remaining difference in uncertainties |\n|---|---|---|---|\n";
      for (std::size_t i = 0; i < targets.size(); ++i) {
        cj["metrics"].push_back({{"metric", targets[i].metric}, {"measured", targets[i].value}, {"simulated", c.simulated[i]},
                                 {"uncertainty", targets[i].uncertainty}, {"sensitivity_per_range", c.sensitivity[i]}});
        md << "| " << targets[i].metric << " | " << targets[i].value << " | " << c.simulated[i] << " | "
           << (c.simulated[i] - targets[i].value) / targets[i].uncertainty << " |\n";
      }
      md << "\nSensitivity (metric change over each parameter's range, in uncertainties) is in comparison.json.\n";
      j["calibration"] = cj;
    }
    WriteFileAtomically(out("comparison.json"), j.dump(2) + "\n");
    WriteFileAtomically(out("comparison.md"), md.str());

    // Track overlay in the original-course frame, full scale.
    Plot p;
    p.title = (kind == "turning" ? std::string("Turning circle") : std::string("Zig-zag")) +
              ", full scale: simulated against the trial";
    p.x_label = "across the original course [m]";
    p.y_label = "along the original course [m]";
    p.equal_aspect = true;
    PlotSeries sim;
    sim.label = "simulated: " + vessel.name;
    CourseFrame(record.ToTrack(), record.execute_time, ls, &sim.y, &sim.x);
    p.series.push_back(sim);
    if (measured_track) {
      PlotSeries meas;
      meas.label = "measured: " + std::filesystem::path(trial_name).filename().string();
      meas.dashed = true;
      CourseFrame(*measured_track, measured_execute, 1.0, &meas.y, &meas.x);
      p.series.push_back(meas);
    }
    for (const auto& r : rows) {
      if (r.name != "steady_turning_diameter_m" || !measured_track.has_value()) {
        if (r.name == "steady_turning_diameter_m") {
          // A summary: draw the measured steady circle through the simulated circle's centre.
          double cx = 0.0, cy = 0.0;
          std::size_t n = 0;
          for (std::size_t i = sim.x.size() / 2; i < sim.x.size(); ++i, ++n) {
            cx += sim.x[i];
            cy += sim.y[i];
          }
          cx /= static_cast<double>(n);
          cy /= static_cast<double>(n);
          PlotSeries circle;
          circle.label = "trial steady diameter " + std::to_string(static_cast<int>(r.measured)) + " m (centred on the simulated circle)";
          circle.dashed = true;
          for (int k = 0; k <= 180; ++k) {
            circle.x.push_back(cx + 0.5 * r.measured * std::cos(2 * M_PI * k / 180));
            circle.y.push_back(cy + 0.5 * r.measured * std::sin(2 * M_PI * k / 180));
          }
          p.series.push_back(circle);
        }
      }
    }
    WriteFileAtomically(out("track_overlay.svg"), RenderSvg(p));

    // Time histories from the execute, full scale: heading change and rudder, and speed.
    Plot heading_plot, speed_plot;
    heading_plot.title = "Heading change and rudder angle from the execute";
    heading_plot.x_label = "t - t_execute [s]";
    heading_plot.y_label = "angle [deg]";
    speed_plot.x_label = "t - t_execute [s]";
    speed_plot.y_label = "speed U [m/s]";
    auto histories = [&](const Track& tr, double t_execute, double length, double time, const std::string& who, bool dashed) {
      PlotSeries psi, delta, speed_series;
      psi.label = "heading change, " + who;
      delta.label = "rudder, " + who;
      speed_series.label = who;
      psi.dashed = delta.dashed = speed_series.dashed = dashed;
      const double psi0 = InterpolateAt(tr.t, tr.psi, t_execute);
      for (std::size_t i = 0; i < tr.size(); ++i) {
        const double t = (tr.t[i] - t_execute) * time;
        psi.x.push_back(t);
        psi.y.push_back(RadToDeg(tr.psi[i] - psi0));
        delta.x.push_back(t);
        delta.y.push_back(RadToDeg(tr.delta[i]));
        speed_series.x.push_back(t);
        speed_series.y.push_back(std::hypot(tr.u[i], tr.v[i]) * length / time);
      }
      heading_plot.series.push_back(psi);
      heading_plot.series.push_back(delta);
      speed_plot.series.push_back(speed_series);
    };
    histories(record.ToTrack(), record.execute_time, ls, ts, "simulated", false);
    if (measured_track) histories(*measured_track, measured_execute, 1.0, 1.0, "measured", true);
    WriteFileAtomically(out("time_histories.svg"), RenderSvg(std::vector<Plot>{heading_plot, speed_plot}));
    folder.Commit();
    std::cout << md.str();
    return 0;
  } catch (...) {
    return tools::ReportFailure(kTool);
  }
}
