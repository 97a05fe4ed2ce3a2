#include "libsim/uncertainty/manoeuvre_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "libsim/errors.hpp"

namespace libsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Output scaling: identity at the vessel file's scale, Froude scaling otherwise.
struct Scale {
  const std::optional<FroudeScaling>& froude;
  double Length(double v) const { return froude ? froude->LengthToFull(v) : v; }
  double Time(double v) const { return froude ? froude->TimeToFull(v) : v; }
  double Speed(double v) const { return froude ? froude->SpeedToFull(v) : v; }
  double Rate(double v) const { return froude ? froude->AngularRateToFull(v) : v; }
};

std::string StepName(std::size_t index, const char* what) {
  char name[48];
  std::snprintf(name, sizeof name, "step_%02zu_%s", index + 1, what);
  return name;
}

void AddTurningMetrics(ManoeuvreRun& run, const TurningCircleMetrics& m, const Scale& s, double L) {
  auto& v = run.metrics;
  v.emplace_back("approach_speed_mps", s.Speed(m.approach_speed_mps));
  v.emplace_back("advance_m", s.Length(m.advance_m));
  v.emplace_back("transfer_m", s.Length(m.transfer_m));
  v.emplace_back("tactical_diameter_m", s.Length(m.tactical_diameter_m));
  v.emplace_back("advance_per_length", m.advance_m / L);
  v.emplace_back("tactical_diameter_per_length", m.tactical_diameter_m / L);
  v.emplace_back("time_to_90deg_s", s.Time(m.time_to_90deg_s));
  v.emplace_back("time_to_180deg_s", s.Time(m.time_to_180deg_s));
  v.emplace_back("distance_to_10deg_heading_m", s.Length(m.distance_to_10deg_heading_m));
  if (m.steady_turning_diameter_m) v.emplace_back("steady_turning_diameter_m", s.Length(*m.steady_turning_diameter_m));
  if (m.steady_speed_mps) v.emplace_back("steady_speed_mps", s.Speed(*m.steady_speed_mps));
  if (m.speed_loss_fraction) v.emplace_back("speed_loss_percent", 100.0 * *m.speed_loss_fraction);
  if (m.steady_rate_of_turn_degps) v.emplace_back("steady_rate_of_turn_degps", s.Rate(*m.steady_rate_of_turn_degps));
  if (m.steady_drift_deg) v.emplace_back("steady_drift_deg", *m.steady_drift_deg);
  if (m.steady_heel_deg) v.emplace_back("steady_heel_deg", *m.steady_heel_deg);
  if (m.steady_trim_deg) v.emplace_back("steady_trim_deg", *m.steady_trim_deg);
  if (m.steady_sinkage_m) v.emplace_back("steady_sinkage_m", s.Length(*m.steady_sinkage_m));
  v.emplace_back("max_heel_deg", m.max_heel_deg);
}

void AddZigZagMetrics(ManoeuvreRun& run, const ZigZagMetrics& m, const Scale& s, double L) {
  auto& v = run.metrics;
  v.emplace_back("initial_turning_time_s", s.Time(m.initial_turning_time_s));
  v.emplace_back("initial_turning_distance_m", s.Length(m.initial_turning_distance_m));
  v.emplace_back("initial_turning_distance_per_length", m.initial_turning_distance_m / L);
  for (std::size_t k = 0; k < m.overshoot_deg.size(); ++k) {
    v.emplace_back("overshoot_" + std::to_string(k + 1) + "_deg", m.overshoot_deg[k]);
    v.emplace_back("time_to_check_yaw_" + std::to_string(k + 1) + "_s", s.Time(m.time_to_check_yaw_s[k]));
  }
  if (m.period_s) v.emplace_back("period_s", s.Time(*m.period_s));
}

// Runs `body` for the run named `name`; a numerical failure is recorded, not thrown.
template <typename Body>
void Attempt(ManoeuvreSetResult& set, const std::string& name, Body body) {
  ManoeuvreRun run;
  run.name = name;
  try {
    body(run);
  } catch (const NumericalError& e) {
    run.metrics.clear();
    run.flags.clear();
    run.track.reset();
    run.failure = e.what();
  }
  set.runs.push_back(std::move(run));
}

}  // namespace

const ManoeuvreRun* ManoeuvreSetResult::Find(const std::string& name) const {
  for (const auto& r : runs) if (r.name == name) return &r;
  return nullptr;
}

std::vector<double> DirectSpiralRudderAngles(double rudder) {
  std::vector<double> angles;
  for (int k = 10; k >= -10; --k) angles.push_back(rudder * k / 10.0);
  for (int k = -9; k <= 10; ++k) angles.push_back(rudder * k / 10.0);
  return angles;
}

std::vector<double> ReverseSpiralRates(double r_max) {
  std::vector<double> rates;
  for (int k = 12; k >= -12; --k) rates.push_back(r_max * k / 12.0);
  return rates;
}

ManoeuvreSetResult RunManoeuvreSet(const Vessel& vessel, const ManoeuvreRequest& request, bool keep_tracks) {
  const Scale s{request.full_scale};
  const double L = vessel.particulars.length;
  const double speed = request.speed;
  // The study needs the tracks and the metrics, not the force of each module at each sample.
  SimulationOptions options = request.options;
  options.record_forces = false;
  ManoeuvreSetResult set;

  auto turning = [&](double rudder, const std::string& name) {
    Attempt(set, name, [&](ManoeuvreRun& run) {
      auto r = SimulateTurningCircle(vessel, {speed, rudder, 0.0}, options);
      AddTurningMetrics(run, r.metrics, s, L);
      run.is_turning_circle = true;
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack();
    });
  };
  auto zigzag = [&](double rudder, double heading, int side, const std::string& name) {
    Attempt(set, name, [&](ManoeuvreRun& run) {
      auto r = SimulateZigZag(vessel, {speed, rudder, heading, side, request.zigzag_switches}, options);
      AddZigZagMetrics(run, r.metrics, s, L);
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack();
    });
  };
  auto stability = [&]() {
    Attempt(set, "straight_line_stability", [&](ManoeuvreRun& run) {
      const auto st = AnalyseStraightLineStability(vessel, speed);
      run.metrics.emplace_back("largest_real_part_per_s",
                               st.largest_real_part / (request.full_scale ? std::sqrt(request.full_scale->scale()) : 1.0));
      run.metrics.emplace_back("sway_yaw_criterion_C", st.criterion);
      run.flags.emplace_back("straight_line_stable", st.stable);
    });
  };

  const std::string& kind = request.kind;
  const double rudder = request.rudder;
  if (kind == "turning") {
    turning(request.side * rudder, "turning_circle");
  } else if (kind == "zigzag") {
    zigzag(rudder, request.heading > 0.0 ? request.heading : rudder, request.side, "zigzag");
  } else if (kind == "spiral") {
    Attempt(set, "direct_spiral", [&](ManoeuvreRun& run) {
      SpiralSpec spec;
      spec.approach_speed = speed;
      spec.rudder_angles = DirectSpiralRudderAngles(rudder);
      const auto r = SimulateDirectSpiral(vessel, spec, options);
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        run.metrics.emplace_back(StepName(i, "r_degps"), s.Rate(r.points[i].rate_of_turn_degps));
      }
    });
  } else if (kind == "reverse-spiral") {
    Attempt(set, "reverse_spiral", [&](ManoeuvreRun& run) {
      const auto tc = SimulateTurningCircle(vessel, {speed, rudder, 0.0}, options);
      if (!tc.metrics.steady_rate_of_turn_degps) {
        throw NumericalError("reverse spiral: the full-rudder turn that sets the rates of turn reached no steady rate");
      }
      ReverseSpiralSpec spec;
      spec.approach_speed = speed;
      spec.rates_of_turn = ReverseSpiralRates(DegToRad(*tc.metrics.steady_rate_of_turn_degps));
      const auto r = SimulateReverseSpiral(vessel, spec, options);
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        run.metrics.emplace_back(StepName(i, "delta_deg"), r.points[i].rudder_deg);
        run.metrics.emplace_back(StepName(i, "r_degps"), s.Rate(r.points[i].rate_of_turn_degps));
      }
      const auto loop = AnalyseInstabilityLoop(r);
      run.metrics.emplace_back("instability_loop_width_deg", loop.width_deg);
      run.metrics.emplace_back("instability_loop_height_degps", s.Rate(loop.height_degps));
    });
  } else if (kind == "pullout") {
    Attempt(set, "pull_out", [&](ManoeuvreRun& run) {
      const auto r = SimulatePullOut(vessel, {speed, request.side * rudder, 0.0, 60.0}, options);
      run.metrics.emplace_back("steady_rate_of_turn_degps", s.Rate(r.metrics.steady_rate_degps));
      run.metrics.emplace_back("residual_rate_of_turn_degps", s.Rate(r.metrics.residual_rate_degps));
      run.flags.emplace_back("returns_to_straight", r.metrics.returns_to_straight);
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack();
    });
  } else if (kind == "disturbance") {
    Attempt(set, "initial_disturbance", [&](ManoeuvreRun& run) {
      DisturbanceSpec spec;
      spec.approach_speed = speed;
      spec.sway_velocity = request.disturb_v;
      spec.yaw_rate = request.disturb_r;
      spec.heel = request.disturb_phi;
      spec.trim = request.disturb_theta;
      const auto r = SimulateDisturbance(vessel, spec, options);
      run.metrics.emplace_back("final_rate_of_turn_degps", s.Rate(r.metrics.final_rate_degps));
      run.metrics.emplace_back("final_sway_mps", s.Speed(r.metrics.final_sway_mps));
      run.metrics.emplace_back("final_heel_deg", r.metrics.final_heel_deg);
      run.metrics.emplace_back("final_trim_change_deg", r.metrics.final_trim_change_deg);
      run.metrics.emplace_back("heading_change_deg", r.metrics.heading_change_deg);
      run.flags.emplace_back("returns_to_equilibrium", r.metrics.returns_to_equilibrium);
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack();
    });
  } else if (kind == "stability") {
    stability();
  } else if (kind == "imo") {
    // IMO MSC.137(76): turning circles at 35 deg or the maximum rudder angle if smaller.
    const double imo_rudder = std::min(DegToRad(35.0), vessel.steering.max_angle);
    turning(imo_rudder, "turning_circle_starboard");
    turning(-imo_rudder, "turning_circle_port");
    zigzag(DegToRad(10.0), DegToRad(10.0), 1, "zigzag_10_10_starboard");
    zigzag(DegToRad(10.0), DegToRad(10.0), -1, "zigzag_10_10_port");
    zigzag(DegToRad(20.0), DegToRad(20.0), 1, "zigzag_20_20_starboard");
    zigzag(DegToRad(20.0), DegToRad(20.0), -1, "zigzag_20_20_port");
    stability();
  } else {
    throw InputError("manoeuvre: expected turning, zigzag, spiral, reverse-spiral, pullout, disturbance, stability or imo, got '" +
                     kind + "'");
  }
  return set;
}

std::vector<ImoCriterion> EvaluateImoCriteria(
    const std::function<double(const std::string& run, const std::string& metric)>& metric, double length,
    double speed) {
  const double LV = length / speed;
  std::vector<ImoCriterion> out;
  auto check = [&](const std::string& name, double value, double limit) {
    out.push_back({name, value, limit, std::isfinite(value) && value <= limit});
  };
  for (const std::string side : {"starboard", "port"}) {
    const std::string tc = "turning_circle_" + side, z10 = "zigzag_10_10_" + side, z20 = "zigzag_20_20_" + side;
    check("advance_" + side + "_per_length", metric(tc, "advance_m") / length, 4.5);
    check("tactical_diameter_" + side + "_per_length", metric(tc, "tactical_diameter_m") / length, 5.0);
    check("initial_turning_distance_" + side + "_per_length", metric(z10, "initial_turning_distance_m") / length, 2.5);
    check("first_overshoot_10_10_" + side + "_deg", metric(z10, "overshoot_1_deg"),
          LV < 10.0 ? 10.0 : LV < 30.0 ? 5.0 + 0.5 * LV : 20.0);
    check("second_overshoot_10_10_" + side + "_deg", metric(z10, "overshoot_2_deg"),
          LV < 10.0 ? 25.0 : LV < 30.0 ? 17.5 + 0.75 * LV : 40.0);
    check("first_overshoot_20_20_" + side + "_deg", metric(z20, "overshoot_1_deg"), 25.0);
  }
  return out;
}

std::vector<std::string> ImoCriterionNames() {
  std::vector<std::string> names;
  for (const auto& c : EvaluateImoCriteria([](const std::string&, const std::string&) { return kNaN; }, 1.0, 1.0)) {
    names.push_back(c.name);
  }
  return names;
}

}  // namespace libsim
