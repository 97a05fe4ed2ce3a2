// planing-simulate: runs the standard manoeuvres of a vessel file and writes a CSV time
// series, a JSON metrics file and SVG plots. Parsing, calling libsim and reporting only.
#include <algorithm>
#include <boost/program_options.hpp>
#include <sstream>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/exit_codes.hpp"
#include "common/options.hpp"
#include "common/output_folder.hpp"
#include "libsim/core/conventions.hpp"
#include "libsim/core/state.hpp"
#include "libsim/core/errors.hpp"
#include "libsim/manoeuvres/imo_criteria.hpp"
#include "libsim/io/manoeuvre_io.hpp"
#include "libsim/io/manoeuvre_report.hpp"
#include "libsim/manoeuvres/manoeuvres.hpp"
#include "libsim/plot/svg_plot.hpp"
#include "libsim/formats/table_io.hpp"
#include "libsim/io/vessel_io.hpp"
#include "libsim/uncertainty/manoeuvre_set.hpp"
#include "libsim/model/vessel_parameters.hpp"
#include "uncertainty_cli.hpp"

namespace po = boost::program_options;
namespace tools = planing::tools;
using nlohmann::json;
using namespace libsim;

namespace {

constexpr const char* kTool = "planing-simulate";

// Accepted flag values (exit 2 outside them, naming the flag):
// - approach speed: Froude numbers U / sqrt(g L) from 0.01 (a ship at about 1 kn; slower,
//   the manoeuvre takes longer than any record and the hull models lose their meaning) to
//   5 (beyond any planing craft);
// - scale: a full-scale ship 1 to 1000 times the length of the model in the vessel file;
// - water density: 900 to 1300 kg/m^3, fresh water to the densest brines;
// - rudder: (0, 90] deg and within the steering gear's limit; the zig-zag switching
//   heading (0, 180) deg, as in a manoeuvre file;
// - disturbance: a sway velocity up to the approach speed, a yaw rate up to 2 U/L (beyond a
//   hard-over turn), heel and trim short of the simulator's divergence limits (80 and 60 deg).
constexpr double kMinFroudeNumber = 0.01, kMaxFroudeNumber = 5.0;
const tools::Range kScaleRange{1.0, 1000.0};
const tools::Range kWaterDensityRange{900.0, 1300.0};
const tools::Range kRudderRange{0.0, 90.0, true, false};
const tools::Range kHeadingRange{0.0, 180.0, true, true};
constexpr double kMaxDisturbanceYawRate = 2.0;  // times U/L
const tools::Range kDisturbanceHeelRange{-80.0, 80.0, true, true};
const tools::Range kDisturbanceTrimRange{-60.0, 60.0, true, true};
// The IMO set runs 20/20 zig-zags: a steering gear that cannot reach 20 deg cannot run it.
constexpr double kImoLargestZigZagDeg = 20.0;

PlotSeries Line(const std::string& label, std::vector<double> x, std::vector<double> y, bool dashed = false) {
  PlotSeries s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  s.dashed = dashed;
  return s;
}

std::string TrackSvg(const std::string& title, const SimulationRecord& rec, const OutputScale& s,
                     const TurningCircleMetrics* m) {
  Plot p;
  p.title = title;
  p.x_label = "y east [m]";
  p.y_label = "x north [m]";
  p.equal_aspect = true;
  std::vector<double> xs, ys;
  for (const auto& x : rec.state) {
    xs.push_back(s.Length(x(kY)));
    ys.push_back(s.Length(x(kX)));
  }
  p.series.push_back(Line("track of the centre of reference", ys.empty() ? xs : xs, ys));
  if (m != nullptr) {
    const double x0 = s.Length(InterpolateAt(rec.t, [&] { std::vector<double> v; for (auto& x : rec.state) v.push_back(x(kX)); return v; }(), rec.execute_time));
    const double y0 = s.Length(InterpolateAt(rec.t, [&] { std::vector<double> v; for (auto& x : rec.state) v.push_back(x(kY)); return v; }(), rec.execute_time));
    // Original course is north in the simulator (heading 0 at the execute).
    const double side = m->direction;
    const double adv = s.Length(m->advance_m), tr = s.Length(m->transfer_m), td = s.Length(m->tactical_diameter_m);
    char text[96];
    std::snprintf(text, sizeof text, "advance %.1f m", adv);
    p.segments.push_back({y0, x0, y0, x0 + adv, text});
    std::snprintf(text, sizeof text, "transfer %.1f m", tr);
    p.segments.push_back({y0, x0 + adv, y0 + side * tr, x0 + adv, text});
    std::snprintf(text, sizeof text, "tactical diameter %.1f m", td);
    p.segments.push_back({y0, x0 + 0.5 * adv, y0 + side * td, x0 + 0.5 * adv, text});
    p.annotations.push_back({y0, x0, "execute"});
  }
  return RenderSvg(p);
}

std::string TimeHistorySvg(const std::string& title, const SimulationRecord& rec, const OutputScale& s, bool zigzag) {
  std::vector<double> t, psi, delta, phi, speed;
  const double psi0 = InterpolateAt(rec.t, [&] { std::vector<double> v; for (auto& x : rec.state) v.push_back(x(kPsi)); return v; }(), rec.execute_time);
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    t.push_back(s.Time(rec.t[i]));
    psi.push_back(RadToDeg(rec.state[i](kPsi) - psi0));
    delta.push_back(RadToDeg(rec.delta[i]));
    phi.push_back(RadToDeg(rec.state[i](kPhi)));
    speed.push_back(s.Speed(rec.state[i].segment<3>(kU).norm()));
  }
  Plot top, bottom;
  top.title = title;
  top.x_label = "t [s]";
  if (zigzag) {
    top.y_label = "angle [deg]";
    top.series = {Line("heading change psi - psi0", t, psi), Line("rudder angle delta", t, delta, true)};
    return RenderSvg(std::vector<Plot>{top});
  }
  top.y_label = "heel phi [deg]";
  top.series = {Line("heel", t, phi)};
  bottom.x_label = "t [s]";
  bottom.y_label = "speed U [m/s]";
  bottom.series = {Line("speed", t, speed)};
  return RenderSvg(std::vector<Plot>{top, bottom});
}

// What the command line (and a manoeuvre file under it) asks for, in the units of the flags.
struct Flags {
  tools::CommonOptions common;
  planing_simulate::MonteCarloFlags monte_carlo;
  std::string vessel_path, manoeuvre_file, manoeuvre, output_dir, side_text, method, sweep, approach;
  bool has_full_length = false;
  bool has_heading = false;
  double disturb_v = 0.0, disturb_r_degps = 0.0, disturb_phi_deg = 0.0, disturb_theta_deg = 0.0;
  double speed_kn = 0.0, speed_mps = 0.0, rudder_deg = 0.0, heading_deg = 0.0, full_length = 0.0, rho_full = 1025.0;
  std::optional<double> file_speed;  ///< the manoeuvre file's speed, when no speed flag overrides it
  po::variables_map vm;
};

// Parses the command line into *flags; false when it asked for --help (printed).
bool ParseOptions(int argc, char** argv, Flags* flags) {
  Flags& f = *flags;
  po::options_description opts(
      "planing-simulate: 6-DOF manoeuvring simulation of a vessel file.\n"
      "Units: speeds in knots (--speed-kn) or m/s (--speed-mps), angles in degrees; positive\n"
      "rudder turns to starboard; commanded angles are relative to the neutral rudder of the\n"
      "trimmed straight approach. With --full-scale-length-m the craft in the vessel file is\n"
      "taken as a model, the speed given is the full-scale one, and every output is Froude-\n"
      "scaled to full scale.\n\nOptions");
  opts.add_options()
      ("help,h", "this text")
      ("vessel", po::value(&f.vessel_path), "vessel YAML file (required)")
      ("manoeuvre-file", po::value(&f.manoeuvre_file), "YAML manoeuvre file (keys in libsim/io/manoeuvre_io.hpp); flags typed on the command line override it")
      ("manoeuvre", po::value(&f.manoeuvre)->default_value("turning"),
       "turning | zigzag | spiral (direct) | reverse-spiral | pullout | disturbance | stability | imo "
       "(turning circles to both sides, 10/10 and 20/20 zig-zags, stability, IMO MSC.137(76) criteria)")
      ("speed-kn", po::value(&f.speed_kn), "approach speed [kn]")
      ("speed-mps", po::value(&f.speed_mps), "approach speed [m/s] (default: the vessel's service speed)")
      ("rudder-deg", po::value(&f.rudder_deg)->default_value(35.0), "rudder or nozzle angle [deg] from the neutral rudder of the approach (turning, zig-zag, pull-out; "
       "for spirals the largest absolute angle), in (0, 90]")
      ("heading-deg", po::value(&f.heading_deg), "zig-zag switching heading [deg], in (0, 180) (default: the rudder angle)")
      ("side", po::value(&f.side_text)->default_value("starboard"), "first rudder side: starboard | port")
      ("method", po::value(&f.method)->default_value("adaptive"), "integrator: adaptive (Dormand-Prince 5(4)) | rk4")
      ("approach", po::value(&f.approach)->default_value("trimmed"),
       "trimmed (straight running solved: rudder at its neutral angle, commanded angles relative to it) | "
       "zero-rudder (settle with the rudder at zero, absolute commands)")
      ("full-scale-length-m", po::value(&f.full_length), "Froude-scale the outputs to this ship length [m]")
      ("full-scale-rho-kgpm3", po::value(&f.rho_full)->default_value(1025.0), "full-scale water density [kg/m^3]")
      ("disturb-v-mps", po::value(&f.disturb_v), "disturbance: added sway velocity [m/s]")
      ("disturb-r-degps", po::value(&f.disturb_r_degps), "disturbance: added yaw rate [deg/s]")
      ("disturb-phi-deg", po::value(&f.disturb_phi_deg), "disturbance: added heel [deg]")
      ("disturb-theta-deg", po::value(&f.disturb_theta_deg), "disturbance: added trim [deg]")
      ("sweep", po::value(&f.sweep), "NAME=v1,v2,...: rerun the manoeuvre for each value of a vessel parameter "
       "(damping.kappa_roll, hull.Nr, hull.Yv.scale, steering.max_rate_deg_per_s, ...) and write sweep.csv")
      ("output", po::value(&f.output_dir)->default_value("output/simulate"),
       "output folder (created if missing; a previous output of this tool is replaced only with --overwrite)");
  planing_simulate::AddMonteCarloOptions(&opts, &f.monte_carlo);
  std::optional<po::variables_map> parsed = tools::ParseCommandLine(
      argc, argv, opts, &f.common,
      "Outputs per manoeuvre in the output folder: <name>.csv (time series, units in the\n"
      "column names, forces per module), <name>_track.svg / <name>_time.svg, and metrics.json.\n"
      "A sweep in which some values fail writes the others and returns 3.\n");
  if (!parsed) return false;
  f.vm = std::move(*parsed);
  f.has_heading = f.vm.count("heading-deg") > 0;
  return true;
}

// The input files exist, and the values typed on the command line are in their ranges (a
// manoeuvre file's values are checked by its reader).
void CheckTypedFlags(const Flags& f) {
  const po::variables_map& vm = f.vm;
  if (f.vessel_path.empty()) throw InputError("--vessel: expected a vessel YAML file, got none (see --help)");
  tools::CheckInputFile("--vessel", f.vessel_path);
  if (!f.manoeuvre_file.empty()) tools::CheckInputFile("--manoeuvre-file", f.manoeuvre_file);
  if (vm.count("rudder-deg") && !vm["rudder-deg"].defaulted()) {
    tools::CheckRange("--rudder-deg", f.rudder_deg, kRudderRange, "a rudder angle", "deg", "the side is --side");
  }
  if (f.has_heading) tools::CheckRange("--heading-deg", f.heading_deg, kHeadingRange, "a switching heading", "deg");
  if (vm.count("full-scale-rho-kgpm3")) {
    tools::CheckRange("--full-scale-rho-kgpm3", f.rho_full, kWaterDensityRange, "a water density", "kg/m^3");
  }
  if (vm.count("disturb-phi-deg")) {
    tools::CheckRange("--disturb-phi-deg", f.disturb_phi_deg, kDisturbanceHeelRange, "a heel disturbance", "deg",
                      "short of the 80 deg capsize limit");
  }
  if (vm.count("disturb-theta-deg")) {
    tools::CheckRange("--disturb-theta-deg", f.disturb_theta_deg, kDisturbanceTrimRange, "a trim disturbance", "deg",
                      "short of the 60 deg divergence limit");
  }
  for (const char* flag : {"disturb-v-mps", "disturb-r-degps", "speed-kn", "speed-mps", "full-scale-length-m"}) {
    if (vm.count(flag)) {
      const double value = vm[flag].as<double>();
      if (!std::isfinite(value)) {
        throw InputError("--" + std::string(flag) + ": expected a finite number, got " + tools::FormatValue(value));
      }
    }
  }
}

// A manoeuvre file gives defaults; a flag typed on the command line wins over it.
void ApplyManoeuvreFile(Flags* flags) {
  Flags& f = *flags;
  if (f.manoeuvre_file.empty()) return;
  const po::variables_map& vm = f.vm;
  const ManoeuvreFile file = LoadManoeuvreFile(f.manoeuvre_file);
  auto take = [&](const char* flag, auto& target, const auto& value) {
    if (value && (!vm.count(flag) || vm[flag].defaulted())) target = *value;
  };
  take("manoeuvre", f.manoeuvre, file.manoeuvre);
  take("rudder-deg", f.rudder_deg, file.rudder_deg);
  take("heading-deg", f.heading_deg, file.heading_deg);
  f.has_heading = f.has_heading || file.heading_deg.has_value();
  take("side", f.side_text, file.side);
  take("method", f.method, file.method);
  take("approach", f.approach, file.approach);
  take("full-scale-rho-kgpm3", f.rho_full, file.full_scale_rho);
  take("disturb-v-mps", f.disturb_v, file.disturb_v);
  take("disturb-r-degps", f.disturb_r_degps, file.disturb_r_degps);
  take("disturb-phi-deg", f.disturb_phi_deg, file.disturb_phi_deg);
  take("disturb-theta-deg", f.disturb_theta_deg, file.disturb_theta_deg);
  if (file.full_scale_length && !vm.count("full-scale-length-m")) {
    f.full_length = *file.full_scale_length;
    f.has_full_length = true;
  }
  if (file.speed && !vm.count("speed-kn") && !vm.count("speed-mps")) f.file_speed = file.speed;
  if (file.sweep_parameter && !vm.count("sweep")) {
    f.sweep = *file.sweep_parameter + "=";
    for (std::size_t i = 0; i < file.sweep_values.size(); ++i) {
      char v[32];
      std::snprintf(v, sizeof v, "%.17g", file.sweep_values[i]);
      f.sweep += (i ? "," : "") + std::string(v);
    }
  }
}

// The Froude scaling of the outputs (--full-scale-length-m or the manoeuvre file), or none.
OutputScale ScaleOfOutputs(const Flags& f, const Vessel& vessel) {
  OutputScale scale;
  if (!f.has_full_length && !f.vm.count("full-scale-length-m")) return scale;
  const double L_model = vessel.particulars.length;
  tools::CheckRange("--full-scale-length-m", f.full_length, {kScaleRange.lower * L_model, kScaleRange.upper * L_model},
                    "a full-scale length", "m", "1 to 1000 times the vessel file's " + tools::FormatValue(L_model) + " m");
  scale.froude.emplace(f.full_length / vessel.particulars.length, vessel.particulars.rho, f.rho_full);
  return scale;
}

// The approach speed of the model [m/s]: a speed flag, the manoeuvre file's speed or the
// vessel's service speed, checked against the Froude number range at the scale it was given.
double ApproachSpeed(const Flags& f, const Vessel& vessel, const OutputScale& scale) {
  const po::variables_map& vm = f.vm;
  double speed = vessel.particulars.service_speed;
  if (vm.count("speed-kn") && vm.count("speed-mps")) throw InputError("give --speed-kn or --speed-mps, not both");
  if (vm.count("speed-kn")) speed = KnotsToMetresPerSecond(f.speed_kn);
  if (vm.count("speed-mps")) speed = f.speed_mps;
  if (f.file_speed) speed = *f.file_speed;
  if ((vm.count("speed-kn") || vm.count("speed-mps") || f.file_speed) && scale.froude) speed = scale.froude->SpeedToModel(speed);
  if (!(speed > 0.0)) throw InputError("approach speed: expected a positive speed (flag or the vessel's service_speed), got " + std::to_string(speed) + " m/s");
  // The speed as given (full scale when scaled) against the Froude number range.
  const double L_given = scale.froude ? scale.froude->LengthToFull(vessel.particulars.length) : vessel.particulars.length;
  const double given = scale.Speed(speed), root_gL = std::sqrt(kGravity * L_given);
  const tools::Range mps{kMinFroudeNumber * root_gL, kMaxFroudeNumber * root_gL};
  const std::string why = "Froude number " + tools::FormatValue(kMinFroudeNumber) + " to " +
                          tools::FormatValue(kMaxFroudeNumber) + " for L = " + tools::FormatValue(L_given) + " m";
  if (vm.count("speed-kn") && !f.file_speed) {
    tools::CheckRange("--speed-kn", f.speed_kn, {MetresPerSecondToKnots(mps.lower), MetresPerSecondToKnots(mps.upper)},
                      "an approach speed", "kn", why);
  } else if (vm.count("speed-mps") && !f.file_speed) {
    tools::CheckRange("--speed-mps", f.speed_mps, mps, "an approach speed", "m/s", why);
  } else {
    tools::CheckRange(f.file_speed ? "the manoeuvre file's speed" : "the vessel's service speed", given, mps,
                      "an approach speed", "m/s", why);
  }
  return speed;
}

// --side as +1 (starboard) or -1 (port).
int FirstSide(const Flags& f) {
  if (f.side_text == "port") return -1;
  if (f.side_text != "starboard") throw InputError("--side: expected starboard or port, got '" + f.side_text + "'");
  return 1;
}

// The integrator and the approach of --method and --approach; the forces are recorded for the
// time series' force columns.
SimulationOptions IntegrationOptions(const Flags& f) {
  SimulationOptions options;
  options.record_forces = true;
  if (f.method == "rk4") options.method = SimulationOptions::Method::kFixedStepRk4;
  else if (f.method != "adaptive") throw InputError("--method: expected adaptive or rk4, got '" + f.method + "'");
  if (f.approach == "zero-rudder") options.approach = SimulationOptions::Approach::kZeroRudder;
  else if (f.approach != "trimmed") throw InputError("--approach: expected trimmed or zero-rudder, got '" + f.approach + "'");
  return options;
}

// The disturbances against the approach speed and the vessel's freedoms, at the scale of the
// flags (full scale when scaled).
void CheckDisturbance(const Flags& f, const Vessel& vessel, const OutputScale& scale, double speed) {
  const double U = scale.Speed(speed), L_given = scale.Length(vessel.particulars.length);
  if (f.vm.count("disturb-v-mps") || f.disturb_v != 0.0) {
    tools::CheckRange("sway disturbance (--disturb-v-mps)", f.disturb_v, {-U, U}, "a sway velocity", "m/s",
                      "up to the approach speed");
  }
  if (f.vm.count("disturb-r-degps") || f.disturb_r_degps != 0.0) {
    const double r_max = RadToDeg(kMaxDisturbanceYawRate * U / L_given);
    tools::CheckRange("yaw disturbance (--disturb-r-degps)", f.disturb_r_degps, {-r_max, r_max}, "a yaw rate", "deg/s",
                      "up to 2 U/L");
  }
  if (f.disturb_phi_deg != 0.0 && !vessel.active_dofs[kRoll]) {
    throw InputError("--disturb-phi-deg: expected 0 for vessel '" + vessel.name + "', which has no roll freedom (dofs), got " +
                     tools::FormatValue(f.disturb_phi_deg));
  }
  if (f.disturb_theta_deg != 0.0 && !vessel.active_dofs[kPitch]) {
    throw InputError("--disturb-theta-deg: expected 0 for vessel '" + vessel.name + "', which has no pitch freedom (dofs), got " +
                     tools::FormatValue(f.disturb_theta_deg));
  }
}

// What the manoeuvre steers with, against the steering gear of `craft` (`which` names it).
void CheckSteering(const Flags& f, const Vessel& craft, const std::string& which) {
  const double limit_deg = RadToDeg(craft.steering.max_angle);
  const std::string& manoeuvre = f.manoeuvre;
  const bool steered = manoeuvre == "turning" || manoeuvre == "zigzag" || manoeuvre == "spiral" ||
                       manoeuvre == "reverse-spiral" || manoeuvre == "pullout";
  if (steered && f.rudder_deg > limit_deg * (1.0 + 1e-12)) {
    throw InputError("--rudder-deg: rudder angle " + std::to_string(f.rudder_deg) + " deg exceeds the steering gear's limit of " +
                     std::to_string(limit_deg) + " deg of " + which);
  }
  if (manoeuvre == "imo" && limit_deg < kImoLargestZigZagDeg * (1.0 - 1e-12)) {
    throw InputError("--manoeuvre imo: expected a steering gear that reaches the 20 deg of the 20/20 zig-zag, got a limit of " +
                     tools::FormatValue(limit_deg) + " deg (steering.max_angle_deg of " + which + ")");
  }
}

// Everything the flags ask of the simulation, checked, in SI at model scale.
ManoeuvreRequest BuildRequest(const Flags& f, const Vessel& vessel, const OutputScale& scale) {
  const double speed = ApproachSpeed(f, vessel, scale);
  const int side = FirstSide(f);
  const SimulationOptions options = IntegrationOptions(f);
  CheckDisturbance(f, vessel, scale, speed);
  CheckSteering(f, vessel, "vessel '" + vessel.name + "'");
  ManoeuvreRequest request;
  request.kind = f.manoeuvre;
  request.speed = speed;
  request.rudder = DegToRad(f.rudder_deg);
  request.heading = DegToRad(f.has_heading ? f.heading_deg : f.rudder_deg);
  request.side = side;
  request.options = options;
  request.full_scale = scale.froude;
  request.disturb_v = scale.froude ? scale.froude->SpeedToModel(f.disturb_v) : f.disturb_v;
  request.disturb_r = DegToRad(scale.froude ? scale.froude->AngularRateToModel(f.disturb_r_degps) : f.disturb_r_degps);
  request.disturb_phi = DegToRad(f.disturb_phi_deg);
  request.disturb_theta = DegToRad(f.disturb_theta_deg);
  return request;
}

// A spiral's rate of turn against its rudder angle, from the run's table.
std::string SpiralSvg(const ReportedRun& run) {
  const bool direct = run.kind == "spiral";
  const auto column = [&](const char* n) {
    return run.table.columns[std::find(run.table.names.begin(), run.table.names.end(), n) - run.table.names.begin()];
  };
  Plot p;
  p.title = run.title;
  p.x_label = "rudder angle delta [deg]";
  p.y_label = direct ? "steady rate of turn r [deg/s]" : "rate of turn r [deg/s]";
  PlotSeries points = Line(direct ? "direct spiral (down then up)" : "reverse spiral (mean rudder for each held rate)",
                           column("delta_deg"), column("r_degps"));
  points.style = PlotSeries::Style::kLineAndMarkers;
  p.series.push_back(points);
  return RenderSvg(p);
}

// The files of each run of a report: its table and its plots, at `file(name)`.
void WriteRunFiles(const ManoeuvreReport& report, const Vessel& craft, const OutputScale& scale,
                   const std::function<std::string(const std::string&)>& file) {
  for (const ReportedRun& run : report.runs) {
    const std::string& name = run.name;
    if (run.kind == "turning") {
      WriteFileAtomically(file(name + ".csv"), run.table.ToCsv());
      WriteFileAtomically(file(name + "_track.svg"), TrackSvg(run.title, *run.record, scale, &*run.turning));
      WriteFileAtomically(file(name + "_time.svg"),
                          TimeHistorySvg(craft.name + ": heel and speed in the turn", *run.record, scale, false));
    } else if (run.kind == "zigzag") {
      WriteFileAtomically(file(name + ".csv"), run.table.ToCsv());
      WriteFileAtomically(file(name + "_time.svg"), TimeHistorySvg(run.title, *run.record, scale, true));
      WriteFileAtomically(file(name + "_track.svg"), TrackSvg(run.title + " track", *run.record, scale, nullptr));
    } else if (run.kind == "spiral" || run.kind == "reverse-spiral") {
      WriteFileAtomically(file(name + ".csv"), run.table.ToCsv());
      WriteFileAtomically(file(name + ".svg"), SpiralSvg(run));
    } else if (run.kind == "pullout") {
      WriteFileAtomically(file(name + ".csv"), run.table.ToCsv());
      WriteFileAtomically(file(name + "_track.svg"), TrackSvg(run.title, *run.record, scale, nullptr));
    } else if (run.kind == "disturbance") {
      WriteFileAtomically(file(name + ".csv"), run.table.ToCsv());
      WriteFileAtomically(file(name + "_time.svg"), TimeHistorySvg(run.title, *run.record, scale, false));
    }
  }
}

// --sweep NAME=v1,v2,...: the parameter, its values and the vessel of each value, every one
// checked (its parameter set, its steering gear) before anything runs.
struct Sweep {
  std::string parameter;
  std::vector<double> values;
  std::vector<Vessel> variants;
};

Sweep ParseSweep(const Flags& f, const Vessel& vessel) {
  Sweep sweep;
  const std::string& text = f.sweep;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--sweep: expected NAME=v1,v2,..., got " + QuoteForMessage(text));
  }
  sweep.parameter = text.substr(0, eq);
  std::stringstream list(text.substr(eq + 1));
  for (std::string item; std::getline(list, item, ',');) {
    const auto value = ParseFiniteNumber(item);
    if (!value) throw InputError("--sweep: expected finite numbers, got " + QuoteForMessage(item));
    sweep.values.push_back(*value);
  }
  if (sweep.values.empty()) throw InputError("--sweep: expected at least one value after '=', got none");
  for (const double value : sweep.values) {
    Vessel variant = vessel;
    SetVesselParameter(&variant, sweep.parameter, value);
    CheckSteering(f, variant, sweep.parameter + " = " + tools::FormatValue(value));
    sweep.variants.push_back(std::move(variant));
  }
  return sweep;
}

// sweep.csv: a row per value (its status, then every numeric metric of the first run that
// finished; NaN where a run failed), columns named by the metrics' JSON pointers
// ("/turning_circle/advance_m" -> "turning_circle.advance_m").
std::string SweepCsv(const Sweep& sweep, const std::vector<json>& flats, const std::vector<std::string>& errors) {
  std::vector<std::string> columns;
  for (const auto& flat : flats) {
    if (flat.is_null()) continue;
    for (auto& [key, v] : flat.items()) if (v.is_number()) columns.push_back(key);
    break;
  }
  std::string csv_text = sweep.parameter + ",status";
  for (auto c : columns) {
    if (!c.empty() && c[0] == '/') c = c.substr(1);
    std::replace(c.begin(), c.end(), '/', '.');
    csv_text += "," + c;
  }
  csv_text += "\n";
  for (std::size_t k = 0; k < sweep.values.size(); ++k) {
    char cell[32];
    std::snprintf(cell, sizeof cell, "%.9g", sweep.values[k]);
    csv_text += std::string(cell) + (errors[k].empty() ? ",ok" : ",failed");
    for (const auto& c : columns) {
      const auto it = flats[k].is_null() ? flats[k].end() : flats[k].find(c);
      const bool have = !flats[k].is_null() && it != flats[k].end() && it->is_number();
      std::snprintf(cell, sizeof cell, "%.9g", have ? it->get<double>() : std::nan(""));
      csv_text += "," + std::string(cell);
    }
    csv_text += "\n";
  }
  return csv_text;
}

// What a sweep left behind: its entry of metrics.json, and the values that failed.
struct SweepOutcome {
  json metrics;
  std::size_t failed = 0;
  std::string failed_values;  ///< "NAME = v, NAME = w" for the message
};

// Runs the sweep with `run` (the manoeuvre on one variant, its metrics into the json) and
// writes sweep.csv at `path`. A value whose run fails is a row of its own (status "failed",
// its message in metrics.json); the others are kept.
SweepOutcome RunSweep(const Sweep& sweep, const Vessel& nominal, const std::string& path,
                      const std::function<void(const Vessel&, json&)>& run) {
  const std::string& parameter = sweep.parameter;
  const std::vector<double>& values = sweep.values;
  tools::Progress("planing-simulate: sweep of %s over %zu values (nominal %g)", parameter.c_str(), values.size(),
                  GetVesselParameter(nominal, parameter));
  SweepOutcome outcome;
  json rows = json::array();
  std::vector<json> flats(values.size());
  std::vector<std::string> errors(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    json m;
    try {
      run(sweep.variants[k], m);
      flats[k] = m.flatten();
      rows.push_back({{"value", values[k]}, {"status", "ok"}, {"metrics", m}});
    } catch (const NumericalError& e) {
      errors[k] = parameter + " = " + tools::FormatValue(values[k]) + ": " + e.what();
      std::fprintf(stderr, "planing-simulate: sweep value failed: %s\n", errors[k].c_str());
      outcome.failed_values += (outcome.failed_values.empty() ? "" : ", ") + parameter + " = " + tools::FormatValue(values[k]);
      ++outcome.failed;
      rows.push_back({{"value", values[k]}, {"status", "failed"}, {"error", errors[k]}});
    }
  }
  WriteFileAtomically(path, SweepCsv(sweep, flats, errors));
  outcome.metrics = {{"parameter", parameter}, {"runs", rows}, {"failed", outcome.failed}};
  return outcome;
}

// Runs the request on `craft` (libsim::SimulateManoeuvre) and adds its metrics to `metrics`;
// with `file` set, writes each run's files there too (a sweep writes only its table). A
// failing run's NumericalError names the run.
void RunManoeuvre(const Vessel& craft, const ManoeuvreRequest& request, const OutputScale& scale, json& metrics,
                  const std::function<std::string(const std::string&)>* file) {
  const ManoeuvreReport report = SimulateManoeuvre(craft, request, file != nullptr, [](const std::string& line) {
    tools::Progress("planing-simulate: %s", line.c_str());
  });
  for (const auto& [key, value] : report.metrics.items()) metrics[key] = value;
  if (file != nullptr) WriteRunFiles(report, craft, scale, *file);
}

}  // namespace

int main(int argc, char** argv) {
  tools::InstallInterruptHandling(kTool);
  try {
    Flags flags;
    if (!ParseOptions(argc, argv, &flags)) return 0;
    CheckTypedFlags(flags);
    ApplyManoeuvreFile(&flags);
    const Vessel vessel = LoadVesselFile(flags.vessel_path);
    const OutputScale scale = ScaleOfOutputs(flags, vessel);
    const ManoeuvreRequest request = BuildRequest(flags, vessel, scale);
    const tools::OutputFolderOptions folder_options{"--output", flags.common.overwrite,
                                                    {flags.vessel_path, flags.manoeuvre_file}};
    if (planing_simulate::MonteCarloRequested(flags.vm, flags.monte_carlo, !flags.sweep.empty())) {
      tools::OutputFolder study(flags.output_dir, kTool, folder_options);
      const std::size_t files =
          planing_simulate::RunMonteCarlo(flags.monte_carlo, vessel, flags.vessel_path, request, study.staging());
      study.Commit();
      // After the commit, so that it names the folder the files are in (not the staging one).
      tools::Progress("planing-simulate: wrote %s (%zu files)", flags.output_dir.c_str(), files);
      return 0;
    }
    const std::optional<Sweep> sweep = flags.sweep.empty() ? std::nullopt : std::optional<Sweep>(ParseSweep(flags, vessel));
    tools::OutputFolder folder(flags.output_dir, kTool, folder_options);
    const std::function<std::string(const std::string&)> file = [&](const std::string& name) { return folder.Path(name); };
    json metrics = MetricsHeader(vessel, flags.vessel_path, request);
    SweepOutcome outcome;
    if (!sweep) {
      RunManoeuvre(vessel, request, scale, metrics, &file);
    } else {
      outcome = RunSweep(*sweep, vessel, file("sweep.csv"),
                         [&](const Vessel& craft, json& m) { RunManoeuvre(craft, request, scale, m, nullptr); });
      metrics["sweep"] = outcome.metrics;
    }
    WriteFileAtomically(file("metrics.json"), metrics.dump(2) + "\n");
    folder.Commit();
    tools::Progress("planing-simulate: wrote %s", (std::filesystem::path(flags.output_dir) / "metrics.json").c_str());
    if (outcome.failed > 0) {
      std::fprintf(stderr,
                   "planing-simulate: numerical failure: %zu of %zu sweep values failed (%s, as said above); the "
                   "others are in %s/sweep.csv, the failures marked \"failed\" and explained in metrics.json\n",
                   outcome.failed, sweep->values.size(), outcome.failed_values.c_str(), flags.output_dir.c_str());
      return tools::kExitNumericalFailure;
    }
    return 0;
  } catch (...) {
    return tools::ReportFailure(kTool);
  }
}
