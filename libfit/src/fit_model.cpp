#include "libfit/fit_model.hpp"

#include "libsim/conventions.hpp"
#include "libsim/yaml_reader.hpp"

namespace libfit {
namespace {

libsim::HydroTerm MakeTerm(const std::string& name, const std::vector<std::string>& basis) {
  libsim::HydroTerm t = libsim::HydroTerm::FromName(name, 0.0);
  t.basis.clear();
  t.coefficients.clear();
  for (const auto& b : basis) {
    t.basis.push_back(libsim::ConditionBasis::Parse(b));
    t.coefficients.push_back(0.0);
  }
  t.origin = libsim::TermOrigin::kFitted;
  return t;
}

}  // namespace

FitModel DefaultPlaningModel(const libsim::ReferenceCondition& reference) {
  const std::vector<std::string> full = {"1", "dU", "dT", "dtheta"};
  const std::vector<std::string> speed = {"1", "dU"};
  const std::vector<std::string> constant = {"1"};
  const std::vector<std::pair<std::string, std::vector<std::string>>> spec = {
      // Zero-motion forces: resistance, running lift, running trim moment.
      {"X0", full}, {"Z0", full}, {"M0", full},
      // Surge force in drift and yaw.
      {"Xvv", constant}, {"Xrr", constant}, {"Xvr", constant},
      // Sway and yaw damping, linear with speed, draught and trim dependence, and nonlinear.
      {"Yv", full}, {"Yr", speed}, {"Yvav", constant}, {"Yvvr", constant}, {"Yvrr", constant}, {"Yrar", constant},
      {"Nv", full}, {"Nr", speed}, {"Nvav", constant}, {"Nvvr", constant}, {"Nvrr", constant}, {"Nrar", constant},
      // Roll, heave and pitch responses to sway and yaw.
      {"Kv", speed}, {"Kr", speed}, {"Kvav", constant},
      {"Zvv", constant}, {"Zrr", constant}, {"Mvv", constant}, {"Mrr", constant},
      // Heel terms from static heel runs.
      {"Yphi", speed}, {"Kphi", speed}, {"Nphi", speed}, {"Zphiphi", constant}, {"Mphiphi", constant},
      // Second and sixth columns of the hydrodynamic mass matrix, linear in speed.
      {"Xvdot", constant}, {"Yvdot", speed}, {"Zvdot", speed}, {"Kvdot", speed}, {"Mvdot", speed}, {"Nvdot", speed},
      {"Xrdot", constant}, {"Yrdot", speed}, {"Zrdot", speed}, {"Krdot", speed}, {"Mrdot", speed}, {"Nrdot", speed},
  };
  std::vector<libsim::HydroTerm> terms;
  for (const auto& [name, basis] : spec) terms.push_back(MakeTerm(name, basis));
  return FreeModel(libsim::HydroModel(reference, terms));
}

FitModel LoadFitModel(const std::string& path, const libsim::ReferenceCondition& reference_default,
                      FitOptions* options) {
  using libsim::yaml::Field;
  using libsim::yaml::Mapping;
  const libsim::yaml::Reader reader(path);
  const YAML::Node document = libsim::yaml::LoadSingleDocument(libsim::yaml::ReadWholeFile(path, "model file"), path,
                                                               "a YAML mapping describing the model to fit");
  const Mapping root(reader, Field{"", YAML::Node(), document}, {"reference", "terms", "loss"});
  libsim::ReferenceCondition reference = reference_default;
  if (const Field* f = root.Find("reference")) {
    const Mapping r(reader, *f, {"U_mps", "draught_m", "trim_deg"});
    reference.speed = r.Positive("U_mps", reference.speed);
    reference.draught = r.Positive("draught_m", reference.draught);
    reference.trim = libsim::DegToRad(r.Number("trim_deg", libsim::RadToDeg(reference.trim)));
  }
  struct Extra {
    std::optional<double> fixed, lower, upper;
    std::optional<std::pair<double, double>> prior;
    std::optional<int> speed_power;
  };
  std::vector<libsim::HydroTerm> terms;
  std::vector<Extra> extras;
  const Mapping list(reader, root.Get("terms", "the terms to fit"));
  for (const Field& entry : list.entries()) {
    const std::string name = entry.key_node.Scalar();
    std::vector<std::string> basis{"1"};
    Extra extra;
    // The basis list: the entry itself, or its "basis" key (copied out of the mapping, which
    // does not outlive this block).
    std::optional<Field> basis_field = entry;
    if (entry.value.IsMap()) {
      const Mapping m(reader, entry, {"basis", "fixed", "lower", "upper", "prior", "U_power"});
      if (const Field* g = m.Find("U_power")) extra.speed_power = reader.Integer(*g);
      basis_field.reset();
      if (const Field* g = m.Find("basis")) basis_field = *g;
      if (const Field* g = m.Find("fixed")) extra.fixed = reader.Number(*g);
      if (const Field* g = m.Find("lower")) extra.lower = reader.Number(*g);
      if (const Field* g = m.Find("upper")) extra.upper = reader.Number(*g);
      if (const Field* g = m.Find("prior")) {
        const Mapping p(reader, *g, {"mean", "sd"});
        extra.prior = std::make_pair(reader.Number(p.Get("mean", "the prior mean")),
                                     reader.Positive(p.Get("sd", "the prior standard deviation")));
      }
    }
    if (basis_field) {
      basis.clear();
      for (const Field& b : reader.Items(*basis_field, "a list of condition basis functions")) basis.push_back(reader.Text(b));
      if (basis.empty()) reader.Fail(*basis_field, "at least one basis function");
    }
    try {
      terms.push_back(MakeTerm(name, basis));
      if (extra.speed_power) terms.back().speed_power = *extra.speed_power;
    } catch (const libsim::InputError& e) {
      reader.Fail(entry, "a term name and condition basis functions", libsim::QuoteForMessage(name) + " (" + libsim::EscapeForMessage(e.what()) + ")");
    }
    extras.push_back(extra);
  }
  FitModel model = FreeModel(libsim::HydroModel(reference, terms));
  std::size_t k = 0;
  for (std::size_t t = 0; t < terms.size(); ++t) {
    for (std::size_t b = 0; b < terms[t].basis.size(); ++b, ++k) {
      // Options apply to the term's constant coefficient (the first basis function).
      if (b != 0) continue;
      if (extras[t].fixed) {
        model.fixed[k] = true;
        Eigen::VectorXd p = model.model.Parameters();
        p(static_cast<Eigen::Index>(k)) = *extras[t].fixed;
        model.model.SetParameters(p);
      }
      model.lower[k] = extras[t].lower;
      model.upper[k] = extras[t].upper;
      model.prior[k] = extras[t].prior;
    }
  }
  if (const Field* f = root.Find("loss")) {
    const Mapping l(reader, *f, {"type", "scale_sigma"});
    static const std::vector<std::string> kinds = {"none", "huber", "cauchy"};
    const std::size_t kind = reader.Choice(l.Get("type", "the loss type"), kinds);
    options->loss = kind == 0 ? FitOptions::Loss::kNone : kind == 1 ? FitOptions::Loss::kHuber : FitOptions::Loss::kCauchy;
    options->loss_scale = l.Positive("scale_sigma", options->loss_scale);
  }
  return model;
}

}  // namespace libfit
