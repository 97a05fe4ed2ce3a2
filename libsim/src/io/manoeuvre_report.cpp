#include "libsim/io/manoeuvre_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libsim/core/state.hpp"
#include "libsim/core/errors.hpp"
#include "libsim/manoeuvres/imo_criteria.hpp"
#include "libsim/formats/table_io.hpp"

namespace libsim {
namespace {

using nlohmann::json;

// Metrics the vessel model cannot produce (a frozen degree of freedom) are listed with the
// reason under "not_modelled" instead of being written as zeros.
void MarkNotModelled(const Vessel& vessel, json& j) {
  json not_modelled;
  for (const std::string name : {"steady_heel_deg", "max_heel_deg", "steady_trim_deg", "steady_sinkage_m"}) {
    const std::string reason = NotModelledReason(vessel, name);
    if (reason.empty()) continue;
    j.erase(name);
    not_modelled[name] = reason;
  }
  if (!not_modelled.empty()) j["not_modelled"] = not_modelled;
}

// Numbers and flags from the library's list (the one the Monte Carlo mode samples), text here.
void AddNamed(const NamedMetrics& named, json& j) {
  for (const auto& [name, value] : named.numbers) j[name] = value;
  for (const auto& [name, value] : named.flags) j[name] = value;
}

json TurningJson(const TurningCircleMetrics& m, const ApproachState& a, const std::optional<FroudeScaling>& s,
                 const Vessel& vessel) {
  json j;
  j["direction"] = m.direction > 0 ? "starboard" : "port";
  j["steady_method"] = SteadyTurnMethodName(m.steady_method);
  j["steady_note"] = m.steady_note;
  AddNamed(TurningCircleNamedMetrics(m, a, vessel, s), j);
  MarkNotModelled(vessel, j);
  return j;
}

json ZigZagJson(const ZigZagMetrics& m, const ApproachState& a, const std::optional<FroudeScaling>& s, double L) {
  json j;
  j["first_side"] = m.first_side > 0 ? "starboard" : "port";
  j["extremum_method"] = m.extremum_method;
  AddNamed(ZigZagNamedMetrics(m, a, L, s), j);
  return j;
}

json ImoJson(const ImoAssessment& imo) {
  json j;
  for (const auto& c : imo.criteria) j[c.name] = {{"value", c.value}, {"limit", c.limit}, {"pass", c.pass}, {"clause", c.clause}};
  j["all_pass"] = imo.all_pass;
  j["L_over_V_s"] = imo.length_over_speed;
  return j;
}

NamedColumns Columns(std::vector<std::string> names) {
  NamedColumns t;
  t.columns.resize(names.size());
  t.names = std::move(names);
  return t;
}

void AddRow(NamedColumns& t, const std::vector<double>& row) {
  for (std::size_t k = 0; k < row.size(); ++k) t.columns[k].push_back(row[k]);
}

}  // namespace

std::string NamedColumns::ToCsv() const {
  CsvWriter csv(names);
  std::vector<double> row(names.size());
  for (std::size_t i = 0; i < rows(); ++i) {
    for (std::size_t k = 0; k < names.size(); ++k) row[k] = columns[k][i];
    csv.AddRow(row);
  }
  return csv.str();
}

NamedColumns TimeSeriesColumns(const SimulationRecord& rec, const Vessel& vessel,
                               const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  std::vector<std::string> names{"t_s", "x_m", "y_m", "z_m", "phi_deg", "theta_deg", "psi_deg",
                                 "u_mps", "v_mps", "w_mps", "p_degps", "q_degps", "r_degps",
                                 "U_mps", "drift_deg", "delta_deg", "delta_command_deg"};
  const bool forces = !rec.forces.empty();
  if (forces) {
    for (std::string& c : ForceColumnNames(vessel)) names.push_back(std::move(c));
  }
  NamedColumns table = Columns(std::move(names));
  for (auto& c : table.columns) c.reserve(rec.t.size());
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const Vector12& x = rec.state[i];
    std::vector<double> row{s.Time(rec.t[i]), s.Length(x(kX)), s.Length(x(kY)), s.Length(x(kZ)),
                            RadToDeg(x(kPhi)), RadToDeg(x(kTheta)), RadToDeg(x(kPsi)), s.Speed(x(kU)), s.Speed(x(kV)),
                            s.Speed(x(kW)), RadToDeg(s.Rate(x(kP))), RadToDeg(s.Rate(x(kQ))), RadToDeg(s.Rate(x(kR))),
                            s.Speed(x.segment<3>(kU).norm()), RadToDeg(DriftAngle(x(kU), x(kV))),
                            RadToDeg(rec.delta[i]), RadToDeg(rec.delta_command[i])};
    if (forces) {
      for (const Vector6& f : rec.forces[i].modules) {
        for (int k = 0; k < 6; ++k) row.push_back(k < 3 ? s.Force(f(k)) : s.Moment(f(k)));
      }
    }
    AddRow(table, row);
  }
  return table;
}

const char* const kMetricsSignConvention =
    "angles in degrees; rudder and nozzle angles > 0 turn the craft to starboard; heading changes > 0 are to "
    "starboard; commanded rudder angles (rudder_deg) are relative to the neutral rudder of the approach";

json ApproachJson(const ApproachState& a, const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  json j;
  j["method"] = a.method == SimulationOptions::Approach::kTrimmed
                    ? "trimmed: straight steady running solved as an equilibrium; commands relative to the neutral rudder"
                    : "zero rudder: a settling run with the rudder at zero; commands absolute";
  j["speed_mps"] = s.Speed(a.speed);
  j["speed_kn"] = MetresPerSecondToKnots(s.Speed(a.speed));
  j["speed_imposed"] = a.speed_imposed;
  j["surge_balanced"] = a.surge_balanced;
  if (!a.surge_balanced) {
    j["note"] = "nothing in the model balances the resistance at this speed (no propeller or waterjet): the craft is "
                "started at the speed as if towed and decelerates from there";
  }
  j["neutral_rudder_deg"] = RadToDeg(a.neutral_delta);
  j["drift_deg"] = RadToDeg(a.drift);
  j["heel_deg"] = RadToDeg(a.heel);
  j["trim_deg"] = RadToDeg(a.trim);
  j["sinkage_m"] = s.Length(a.sinkage);
  j["heading_rate_degps"] = RadToDeg(s.Rate(a.heading_rate));
  json rates = json::array(), thrusts = json::array();
  for (double n : a.propulsion.propeller_rates) rates.push_back(s.froude ? n / std::sqrt(s.froude->scale()) : n);
  for (double t : a.propulsion.waterjet_thrusts) thrusts.push_back(s.Force(t));
  j["propeller_rates_rps"] = rates;
  j["waterjet_thrusts_N"] = thrusts;
  return j;
}

json MetricsHeader(const Vessel& vessel, const std::string& vessel_file, const ManoeuvreRequest& request) {
  const OutputScale scale{request.full_scale};
  json metrics;
  metrics["vessel"] = vessel.name;
  metrics["vessel_file"] = vessel_file;
  metrics["manoeuvre"] = request.kind;
  metrics["scale"] = request.full_scale ? "full (Froude-scaled from the model)" : "as in the vessel file";
  metrics["sign_convention"] = kMetricsSignConvention;
  metrics["requested_speed_kn"] = MetresPerSecondToKnots(scale.Speed(request.speed));
  // The speed every manoeuvre started from (the trimmed approach imposes the requested one
  // unless the vessel's propulsion is fixed; the zero-rudder approach settles to its own).
  const ApproachState approach = SolveApproach(vessel, request.speed, request.options);
  metrics["approach_speed_kn"] = MetresPerSecondToKnots(scale.Speed(approach.speed));
  metrics["approach"] = ApproachJson(approach, request.full_scale);
  return metrics;
}

ManoeuvreReport SimulateManoeuvre(const Vessel& craft, const ManoeuvreRequest& request, bool record_tables,
                                  const std::function<void(const std::string&)>& progress) {
  const std::optional<FroudeScaling>& froude = request.full_scale;
  const OutputScale scale{froude};
  const SimulationOptions& options = request.options;
  const double speed = request.speed, rudder = request.rudder, L = craft.particulars.length;
  const double heading = request.heading > 0.0 ? request.heading : rudder;
  const int side = request.side;
  ManoeuvreReport report;
  json& metrics = report.metrics;
  // The run in progress, named in a numerical failure's message.
  std::string current;
  auto say = [&](const char* format, auto... args) {
    if (!progress) return;
    char text[256];
    std::snprintf(text, sizeof text, format, args...);
    progress(text);
  };
  auto keep = [&](ReportedRun run) {
    if (record_tables) report.runs.push_back(std::move(run));
  };
  auto turning = [&](double turn_rudder, const std::string& name) {
    current = name;
    say("%s: turning circle, rudder %+.1f deg from neutral", name.c_str(), RadToDeg(turn_rudder));
    auto r = SimulateTurningCircle(craft, {speed, turn_rudder, 0.0}, options);
    metrics[name] = TurningJson(r.metrics, r.record.approach, froude, craft);
    if (record_tables) {
      char title[160];
      std::snprintf(title, sizeof title, "%s: turning circle, rudder %+.1f deg from neutral", craft.name.c_str(),
                    RadToDeg(turn_rudder));
      keep({name, "turning", title, TimeSeriesColumns(r.record, craft, froude), std::move(r.record), r.metrics});
    }
    return r.metrics;
  };
  auto zigzag = [&](double angle, double check, int s, const std::string& name) {
    current = name;
    say("%s: zig-zag %.0f/%.0f, first to %s", name.c_str(), RadToDeg(angle), RadToDeg(check), s > 0 ? "starboard" : "port");
    ZigZagSpec spec{speed, angle, check, s, request.zigzag_switches};
    auto r = SimulateZigZag(craft, spec, options);
    metrics[name] = ZigZagJson(r.metrics, r.record.approach, froude, L);
    if (record_tables) keep({name, "zigzag", craft.name + ": " + name, TimeSeriesColumns(r.record, craft, froude), std::move(r.record), {}});
    return r.metrics;
  };
  auto stability = [&]() {
    current = "straight_line_stability";
    const auto st = AnalyseStraightLineStability(craft, speed);
    const double rate = froude ? 1.0 / std::sqrt(froude->scale()) : 1.0;
    json j;
    j["about"] = "trimmed straight running at the approach speed (neutral rudder, drift, heel and trim of the approach)";
    AddNamed(StabilityNamedMetrics(st, froude), j);
    json eigenvalues = json::array();
    for (std::size_t k = 0; k < st.eigenvalue_real.size(); ++k) {
      eigenvalues.push_back({{"real_per_s", st.eigenvalue_real[k] * rate}, {"imag_per_s", st.eigenvalue_imag[k] * rate}});
    }
    j["eigenvalues"] = eigenvalues;
    metrics["straight_line_stability"] = j;
  };
  try {
    const std::string& manoeuvre = request.kind;
    if (manoeuvre == "turning") {
      turning(side * rudder, "turning_circle");
    } else if (manoeuvre == "zigzag") {
      zigzag(rudder, heading, side, "zigzag");
    } else if (manoeuvre == "spiral") {
      SpiralSpec spec;
      spec.approach_speed = speed;
      spec.rudder_angles = DirectSpiralRudderAngles(rudder);
      current = "direct spiral";
      say("direct spiral, %zu rudder steps", spec.rudder_angles.size());
      const auto r = SimulateDirectSpiral(craft, spec, options);
      NamedColumns table = Columns({"step", "delta_deg", "r_degps", "U_mps", "steady"});
      json steps = json::array();
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        const auto& pt = r.points[i];
        const double rate = scale.Rate(RadToDeg(pt.rate_of_turn_radps));
        const double rudder_deg = RadToDeg(pt.rudder_rad);
        AddRow(table, {static_cast<double>(i + 1), rudder_deg, rate, scale.Speed(pt.speed_mps), pt.steady ? 1.0 : 0.0});
        steps.push_back({{"delta_deg", rudder_deg}, {"r_degps", rate}, {"steady", pt.steady}});
      }
      metrics["direct_spiral"] = steps;
      keep({"spiral", "spiral", craft.name + ": direct spiral", std::move(table), std::nullopt, std::nullopt});
    } else if (manoeuvre == "reverse-spiral") {
      current = "reverse spiral";
      // Rates of turn from the steady rate of a turn at the full rudder angle.
      const ReverseSpiralSpec spec = ReverseSpiralAtFullRudder(craft, speed, rudder, options);
      say("reverse spiral, %zu rates of turn", spec.rates_of_turn.size());
      const auto r = SimulateReverseSpiral(craft, spec, options);
      const auto loop = AnalyseInstabilityLoop(r);
      NamedColumns table = Columns({"step", "r_command_degps", "r_degps", "delta_deg", "delta_scatter_deg", "U_mps", "saturated"});
      json steps = json::array();
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        const auto& pt = r.points[i];
        const double rate = scale.Rate(RadToDeg(pt.rate_of_turn_radps)), rudder_deg = RadToDeg(pt.rudder_rad);
        AddRow(table, {static_cast<double>(i + 1), scale.Rate(RadToDeg(pt.commanded_rate_radps)), rate, rudder_deg,
                       RadToDeg(pt.rudder_scatter_rad), scale.Speed(pt.speed_mps), pt.saturated ? 1.0 : 0.0});
        steps.push_back({{"delta_deg", rudder_deg}, {"r_degps", rate}, {"saturated", pt.saturated}});
      }
      metrics["reverse_spiral"] = steps;
      metrics["instability_loop"] = {{"width_deg", RadToDeg(loop.width_rad)}, {"height_degps", scale.Rate(RadToDeg(loop.height_radps))}};
      keep({"reverse_spiral", "reverse-spiral", craft.name + ": reverse spiral", std::move(table), std::nullopt, std::nullopt});
    } else if (manoeuvre == "pullout") {
      current = "pull-out";
      say("pull-out after a %+.1f deg turn", RadToDeg(side * rudder));
      auto r = SimulatePullOut(craft, {speed, side * rudder, 0.0, 60.0}, options);
      AddNamed(PullOutNamedMetrics(r.metrics, froude), metrics["pull_out"]);
      if (record_tables) keep({"pullout", "pullout", craft.name + ": pull-out", TimeSeriesColumns(r.record, craft, froude), std::move(r.record), {}});
    } else if (manoeuvre == "disturbance") {
      current = "initial disturbance";
      say("initial disturbance");
      auto r = SimulateDisturbance(craft, RequestedDisturbance(request, speed), options);
      AddNamed(DisturbanceNamedMetrics(r.metrics, froude), metrics["initial_disturbance"]);
      if (record_tables) {
        keep({"disturbance", "disturbance", craft.name + ": initial disturbance", TimeSeriesColumns(r.record, craft, froude),
              std::move(r.record), {}});
      }
    } else if (manoeuvre == "stability") {
      stability();
    } else if (manoeuvre == "imo") {
      current = "approach";
      const double neutral = SolveApproach(craft, speed, options).neutral_delta;
      const ImoManoeuvreSet set = RunImoManoeuvreSet(craft.steering.max_angle, neutral, turning, zigzag);
      stability();
      // L/V of the ship (full scale when scaled), V the speed the manoeuvres started from.
      const double approach_speed = set.turning_starboard.approach_speed_mps;
      metrics["imo_msc137_76"] =
          ImoJson(AssessImoMsc137(set, L, scale.Length(L) / scale.Speed(approach_speed)));
    } else {
      throw InputError("--manoeuvre: expected turning, zigzag, spiral, reverse-spiral, pullout, disturbance, stability or imo, got '" +
                       manoeuvre + "'");
    }
  } catch (const NumericalError& e) {
    throw NumericalError(current + ": " + e.what());
  }
  return report;
}

}  // namespace libsim
