#include "libsim/uncertainty/manoeuvre_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libsim/core/errors.hpp"
#include "libsim/manoeuvres/spiral_metrics.hpp"

namespace libsim {
namespace {

std::string StepName(std::size_t index, const char* what) {
  char name[48];
  std::snprintf(name, sizeof name, "step_%02zu_%s", index + 1, what);
  return name;
}

void Take(ManoeuvreRun& run, NamedMetrics m) {
  run.metrics = std::move(m.numbers);
  run.flags = std::move(m.flags);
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

NamedMetrics TurningCircleNamedMetrics(const TurningCircleMetrics& m, const ApproachState& approach,
                                       const Vessel& vessel, const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  const double L = vessel.particulars.length;
  NamedMetrics out;
  auto& v = out.numbers;
  auto add = [&](const std::string& name, double value) {
    if (NotModelledReason(vessel, name).empty()) v.emplace_back(name, value);
  };
  add("approach_speed_mps", s.Speed(m.approach_speed_mps));
  add("execute_time_s", s.Time(m.execute_time_s));
  add("neutral_rudder_deg", RadToDeg(approach.neutral_delta));
  add("rudder_deg", RadToDeg(m.rudder));
  add("advance_m", s.Length(m.advance_m));
  add("transfer_m", s.Length(m.transfer_m));
  add("tactical_diameter_m", s.Length(m.tactical_diameter_m));
  add("advance_per_length", m.advance_m / L);
  add("tactical_diameter_per_length", m.tactical_diameter_m / L);
  add("time_to_90deg_s", s.Time(m.time_to_90deg_s));
  add("time_to_180deg_s", s.Time(m.time_to_180deg_s));
  add("distance_to_10deg_heading_m", s.Length(m.distance_to_10deg_heading_m));
  if (m.steady_deviation) add("steady_deviation_percent", 100.0 * *m.steady_deviation);
  if (m.steady_turning_diameter_m) add("steady_turning_diameter_m", s.Length(*m.steady_turning_diameter_m));
  if (m.steady_speed_mps) add("steady_speed_mps", s.Speed(*m.steady_speed_mps));
  if (m.speed_loss_fraction) add("speed_loss_percent", 100.0 * *m.speed_loss_fraction);
  if (m.steady_rate_of_turn_radps) add("steady_rate_of_turn_degps", s.Rate(RadToDeg(*m.steady_rate_of_turn_radps)));
  if (m.steady_drift_rad) add("steady_drift_deg", RadToDeg(*m.steady_drift_rad));
  if (m.steady_heel_rad) add("steady_heel_deg", RadToDeg(*m.steady_heel_rad));
  if (m.steady_trim_rad) add("steady_trim_deg", RadToDeg(*m.steady_trim_rad));
  if (m.steady_sinkage_m) add("steady_sinkage_m", s.Length(*m.steady_sinkage_m));
  add("max_heel_deg", RadToDeg(m.max_heel_rad));
  out.flags.emplace_back("steady_state_reached", m.steady_state_reached);
  return out;
}

NamedMetrics ZigZagNamedMetrics(const ZigZagMetrics& m, const ApproachState& approach, double length,
                                const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  NamedMetrics out;
  auto& v = out.numbers;
  v.emplace_back("rudder_deg", RadToDeg(m.rudder_rad));
  v.emplace_back("switching_heading_deg", RadToDeg(m.heading_rad));
  v.emplace_back("approach_speed_mps", s.Speed(approach.speed));
  v.emplace_back("execute_time_s", s.Time(m.execute_time_s));
  v.emplace_back("neutral_rudder_deg", RadToDeg(approach.neutral_delta));
  v.emplace_back("initial_turning_time_to_switching_heading_s", s.Time(m.initial_turning_time_to_switching_heading_s));
  if (m.initial_turning_time_to_rudder_reversal_s) {
    v.emplace_back("initial_turning_time_to_rudder_reversal_s", s.Time(*m.initial_turning_time_to_rudder_reversal_s));
  }
  v.emplace_back("initial_turning_distance_m", s.Length(m.initial_turning_distance_m));
  v.emplace_back("initial_turning_distance_per_length", m.initial_turning_distance_m / length);
  for (std::size_t k = 0; k < m.overshoot_rad.size(); ++k) {
    v.emplace_back("overshoot_" + std::to_string(k + 1) + "_deg", RadToDeg(m.overshoot_rad[k]));
    v.emplace_back("time_to_check_yaw_" + std::to_string(k + 1) + "_s", s.Time(m.time_to_check_yaw_s[k]));
  }
  if (m.period_s) v.emplace_back("period_s", s.Time(*m.period_s));
  return out;
}

NamedMetrics StabilityNamedMetrics(const StraightLineStability& st, const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  // Froude scaling of the linearisation: rates and eigenvalues as 1/time; C as the product
  // force / speed times moment times time (Y_v N_r).
  const double rate = full_scale ? 1.0 / std::sqrt(full_scale->scale()) : 1.0;
  const double c_scale = s.Force(1.0) * s.Moment(1.0) * s.Time(1.0) / s.Speed(1.0);
  NamedMetrics out;
  auto& v = out.numbers;
  v.emplace_back("neutral_rudder_deg", RadToDeg(st.about.neutral_delta));
  v.emplace_back("drift_deg", RadToDeg(st.about.drift));
  v.emplace_back("speed_mps", s.Speed(st.about.speed));
  v.emplace_back("largest_real_part_per_s", st.largest_real_part * rate);
  v.emplace_back("sway_yaw_criterion_C_N2s2", st.criterion * c_scale);
  v.emplace_back("sway_yaw_criterion_C_prime", st.criterion_prime);
  v.emplace_back("nomoto_gain_K_per_s", st.nomoto_gain * rate);
  v.emplace_back("nomoto_time_constant_T_s", s.Time(st.nomoto_time_constant));
  out.flags.emplace_back("straight_line_stable", st.stable);
  return out;
}

NamedMetrics PullOutNamedMetrics(const PullOutMetrics& m, const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  NamedMetrics out;
  out.numbers = {{"steady_rate_of_turn_degps", s.Rate(RadToDeg(m.steady_rate_radps))},
                 {"residual_rate_of_turn_degps", s.Rate(RadToDeg(m.residual_rate_radps))}};
  out.flags = {{"returns_to_straight", m.returns_to_straight}};
  return out;
}

NamedMetrics DisturbanceNamedMetrics(const DisturbanceMetrics& m, const std::optional<FroudeScaling>& full_scale) {
  const OutputScale s{full_scale};
  NamedMetrics out;
  out.numbers = {{"final_rate_of_turn_degps", s.Rate(RadToDeg(m.final_rate_radps))},
                 {"final_sway_mps", s.Speed(m.final_sway_mps)},
                 {"final_heel_deg", RadToDeg(m.final_heel_rad)},
                 {"final_trim_change_deg", RadToDeg(m.final_trim_change_rad)},
                 {"heading_change_deg", RadToDeg(m.heading_change_rad)}};
  out.flags = {{"returns_to_equilibrium", m.returns_to_equilibrium}};
  return out;
}

NamedMetrics ImoNamedMetrics(const ImoAssessment& assessment) {
  NamedMetrics out;
  for (const auto& c : assessment.criteria) {
    out.numbers.emplace_back(c.name, c.value);
    out.numbers.emplace_back(c.name + "_limit", c.limit);
    out.flags.emplace_back(c.name + "_pass", c.pass);
  }
  out.numbers.emplace_back("L_over_V_s", assessment.length_over_speed);
  out.flags.emplace_back("all_pass", assessment.all_pass);
  return out;
}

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

ReverseSpiralSpec ReverseSpiralAtFullRudder(const Vessel& vessel, double speed, double rudder,
                                            const SimulationOptions& options) {
  const auto tc = SimulateTurningCircle(vessel, {speed, rudder, 0.0}, options);
  if (!tc.metrics.steady_rate_of_turn_radps) {
    throw NumericalError("the full-rudder turn that sets the rates of turn of the reverse spiral reached no steady rate (" +
                         tc.metrics.steady_note + ")");
  }
  ReverseSpiralSpec spec;
  spec.approach_speed = speed;
  spec.rates_of_turn = ReverseSpiralRates(*tc.metrics.steady_rate_of_turn_radps);
  return spec;
}

DisturbanceSpec RequestedDisturbance(const ManoeuvreRequest& request, double speed) {
  DisturbanceSpec spec;
  spec.approach_speed = speed;
  spec.sway_velocity = request.disturb_v;
  spec.yaw_rate = request.disturb_r;
  spec.heel = request.disturb_phi;
  spec.trim = request.disturb_theta;
  return spec;
}

ManoeuvreSetResult RunManoeuvreSet(const Vessel& vessel, const ManoeuvreRequest& request, bool keep_tracks) {
  const std::optional<FroudeScaling>& scale = request.full_scale;
  const double L = vessel.particulars.length;
  const double speed = request.speed;
  // The study needs the tracks and the metrics, not the force of each module at each sample.
  SimulationOptions options = request.options;
  options.record_forces = false;
  ManoeuvreSetResult set;

  auto turning = [&](double rudder, const std::string& name, TurningCircleMetrics* kept = nullptr) {
    Attempt(set, name, [&](ManoeuvreRun& run) {
      auto r = SimulateTurningCircle(vessel, {speed, rudder, 0.0}, options);
      Take(run, TurningCircleNamedMetrics(r.metrics, r.record.approach, vessel, scale));
      run.is_turning_circle = true;
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack(vessel.active_dofs);
      if (kept != nullptr) *kept = r.metrics;
    });
  };
  auto zigzag = [&](double rudder, double heading, int side, const std::string& name, ZigZagMetrics* kept = nullptr) {
    Attempt(set, name, [&](ManoeuvreRun& run) {
      auto r = SimulateZigZag(vessel, {speed, rudder, heading, side, request.zigzag_switches}, options);
      Take(run, ZigZagNamedMetrics(r.metrics, r.record.approach, L, scale));
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack(vessel.active_dofs);
      if (kept != nullptr) *kept = r.metrics;
    });
  };
  auto stability = [&]() {
    Attempt(set, "straight_line_stability",
            [&](ManoeuvreRun& run) { Take(run, StabilityNamedMetrics(AnalyseStraightLineStability(vessel, speed), scale)); });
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
      spec.rudder_angles = request.spiral_rudder_angles.empty() ? DirectSpiralRudderAngles(rudder) : request.spiral_rudder_angles;
      const auto r = SimulateDirectSpiral(vessel, spec, options);
      std::vector<SpiralSteadyPoint> steady;
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        run.metrics.emplace_back(StepName(i, "r_degps"), OutputScale{scale}.Rate(RadToDeg(r.points[i].rate_of_turn_radps)));
        steady.push_back({r.points[i].rudder_rad, r.points[i].rate_of_turn_radps, r.points[i].steady});
      }
      const DirectSpiralAnalysis a = AnalyseDirectSpiral(steady);
      run.metrics.emplace_back("largest_rate_of_turn_degps", OutputScale{scale}.Rate(RadToDeg(a.largest_rate_of_turn)));
      run.metrics.emplace_back("unattainable_rate_degps", OutputScale{scale}.Rate(RadToDeg(a.unattainable_rate)));
    });
  } else if (kind == "reverse-spiral") {
    Attempt(set, "reverse_spiral", [&](ManoeuvreRun& run) {
      const auto r = SimulateReverseSpiral(vessel, ReverseSpiralAtFullRudder(vessel, speed, rudder, options), options);
      for (std::size_t i = 0; i < r.points.size(); ++i) {
        run.metrics.emplace_back(StepName(i, "delta_deg"), RadToDeg(r.points[i].rudder_rad));
        run.metrics.emplace_back(StepName(i, "r_degps"), OutputScale{scale}.Rate(RadToDeg(r.points[i].rate_of_turn_radps)));
      }
      std::vector<SpiralSteadyPoint> held;
      for (const auto& p : r.points) {
        if (!p.saturated) held.push_back({p.rudder_rad, p.rate_of_turn_radps, true});
      }
      run.metrics.emplace_back("unattainable_rate_degps", OutputScale{scale}.Rate(RadToDeg(ReverseSpiralUnattainableRate(held))));
      const auto loop = AnalyseInstabilityLoop(r);
      run.metrics.emplace_back("instability_loop_width_deg", RadToDeg(loop.width_rad));
      run.metrics.emplace_back("instability_loop_height_degps", OutputScale{scale}.Rate(RadToDeg(loop.height_radps)));
    });
  } else if (kind == "pullout") {
    Attempt(set, "pull_out", [&](ManoeuvreRun& run) {
      const auto r = SimulatePullOut(vessel, {speed, request.side * rudder, 0.0, 60.0}, options);
      Take(run, PullOutNamedMetrics(r.metrics, scale));
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack(vessel.active_dofs);
    });
  } else if (kind == "disturbance") {
    Attempt(set, "initial_disturbance", [&](ManoeuvreRun& run) {
      const auto r = SimulateDisturbance(vessel, RequestedDisturbance(request, speed), options);
      Take(run, DisturbanceNamedMetrics(r.metrics, scale));
      run.execute_time = r.record.execute_time;
      if (keep_tracks) run.track = r.record.ToTrack(vessel.active_dofs);
    });
  } else if (kind == "stability") {
    stability();
  } else if (kind == "set") {
    if (request.parts.empty()) throw InputError("manoeuvre set: expected at least one part, got none");
    for (const auto& part : request.parts) {
      if (part.kind == "set") throw InputError("manoeuvre set: expected parts that are single manoeuvres, got a nested set");
      ManoeuvreRequest p = part;
      p.options = request.options;
      p.full_scale = request.full_scale;
      for (auto& run : RunManoeuvreSet(vessel, p, keep_tracks).runs) {
        if (set.Find(run.name) != nullptr) {
          throw InputError("manoeuvre set: expected parts with runs of different names, got '" + run.name + "' twice");
        }
        set.runs.push_back(std::move(run));
      }
    }
  } else if (kind == "imo") {
    double neutral = 0.0;
    bool approach_found = true;
    try {
      neutral = SolveApproach(vessel, speed, options).neutral_delta;
    } catch (const NumericalError&) {
      approach_found = false;  // every run below fails on it and says why
    }
    const std::size_t first = set.runs.size();
    // A failed run leaves its metrics defaulted; the criteria below are judged only when none failed.
    const ImoManoeuvreSet imo = RunImoManoeuvreSet(
        vessel.steering.max_angle, neutral,
        [&](double turn_rudder, const std::string& name) {
          TurningCircleMetrics kept;
          turning(turn_rudder, name, &kept);
          return kept;
        },
        [&](double zigzag_rudder, double heading, int side, const std::string& name) {
          ZigZagMetrics kept;
          zigzag(zigzag_rudder, heading, side, name, &kept);
          return kept;
        });
    stability();
    ManoeuvreRun judged;
    judged.name = "imo_msc137_76";
    std::string failed;
    for (std::size_t i = first; i < first + 6; ++i) {
      if (!set.runs[i].failure.empty()) failed += (failed.empty() ? "" : ", ") + set.runs[i].name;
    }
    if (!approach_found || !failed.empty()) {
      judged.failure = "the criteria need every run of the set; failed: " + (failed.empty() ? "the approach" : failed);
    } else {
      try {
        // L/V of the ship (full scale when scaled), V the speed the manoeuvres started from.
        const OutputScale s{scale};
        Take(judged, ImoNamedMetrics(AssessImoMsc137(imo, L, s.Length(L) / s.Speed(imo.turning_starboard.approach_speed_mps))));
      } catch (const InputError& e) {
        judged.failure = std::string("the IMO criteria could not be judged: ") + e.what();
      }
    }
    set.runs.push_back(std::move(judged));
  } else {
    throw InputError("manoeuvre: expected turning, zigzag, spiral, reverse-spiral, pullout, disturbance, stability, imo or set, got '" +
                     kind + "'");
  }
  return set;
}

}  // namespace libsim
