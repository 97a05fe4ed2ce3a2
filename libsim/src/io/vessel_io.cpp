#include "libsim/io/vessel_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "libsim/core/conventions.hpp"
#include "libsim/core/errors.hpp"
#include "formats/yaml_reader.hpp"

namespace libsim {
namespace {

using yaml::Field;
using yaml::Mapping;
using yaml::Position;
using yaml::PositionOf;
using yaml::Reader;
using yaml::Fail;
using yaml::Quoted;
using yaml::Describe;
using yaml::JoinNames;
using yaml::Suggestion;

constexpr std::array<const char*, 6> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// ---------------------------------------------------------------------------------------
// The sections of a vessel file.

Particulars ReadParticulars(const Reader& reader, const Field& field) {
  const Mapping map(reader, field,
                    {"Lpp_m", "beam_m", "draught_m", "displacement_m3", "rho_kgpm3",
                     "cor_above_baseline_m", "service_speed_mps", "service_speed_kn"});
  Particulars p;
  p.length = reader.Positive(map.Get("Lpp_m", "the length between perpendiculars [m]"));
  p.beam = reader.Positive(map.Get("beam_m", "the beam [m]"));
  p.draught = reader.Positive(map.Get("draught_m", "the design draught [m]"));
  p.displacement_volume =
      reader.Positive(map.Get("displacement_m3", "the displacement volume [m^3]"));
  p.rho = map.Positive("rho_kgpm3", p.rho);
  p.cor_above_baseline = map.Number("cor_above_baseline_m", p.cor_above_baseline);
  if (const Field* speed = map.OneOf("service_speed_mps", "service_speed_kn", false, "")) {
    const double value = reader.Positive(*speed);
    p.service_speed = speed->key_node.Scalar() == "service_speed_kn"
                          ? KnotsToMetresPerSecond(value)
                          : value;
  }
  return p;
}

std::array<bool, 6> ReadDofs(const Reader& reader, const Field& field) {
  std::array<bool, 6> active{false, false, false, false, false, false};
  const std::vector<std::string> names(kDofNames.begin(), kDofNames.end());
  const auto items = reader.Items(field, "a sequence of degrees of freedom (" +
                                             JoinNames(names, ", ") + ")");
  if (items.empty()) reader.Fail(field, "at least one degree of freedom");
  for (const auto& item : items) {
    const std::size_t dof = reader.Choice(item, names);
    if (active[dof]) reader.Fail(item, "each degree of freedom once", "'" + names[dof] + "' again");
    active[dof] = true;
  }
  return active;
}

MassProperties ReadMass(const Reader& reader, const Field& field, const Particulars& particulars,
                        const std::array<bool, 6>& active) {
  const Mapping map(reader, field,
                    {"mass_kg", "mass_from_displacement", "cg_from_cor_m", "inertia_kgm2",
                     "radii_of_gyration_m"});
  MassProperties mass;
  const Field* given = map.OneOf("mass_kg", "mass_from_displacement", true,
                                 "the mass in kg or mass_from_displacement: true");
  if (given->key_node.Scalar() == "mass_kg") {
    mass.mass = reader.Positive(*given);
  } else {
    if (!reader.Boolean(*given)) {
      reader.Fail(*given, "true (or give mass_kg instead)");
    }
    mass.mass = particulars.rho * particulars.displacement_volume;
  }
  mass.cg_from_cor =
      reader.Vector3(map.Get("cg_from_cor_m", "the CG from the COR [xG, yG, zG] in m"));

  const Field* inertia = map.OneOf("inertia_kgm2", "radii_of_gyration_m", true,
                                   "the inertia about the CG or the radii of gyration");
  const bool radii = inertia->key_node.Scalar() == "radii_of_gyration_m";
  const std::array<std::string, 3> diagonal =
      radii ? std::array<std::string, 3>{"kxx", "kyy", "kzz"}
            : std::array<std::string, 3>{"Ixx", "Iyy", "Izz"};
  const Mapping values = radii ? Mapping(reader, *inertia, {"kxx", "kyy", "kzz"})
                               : Mapping(reader, *inertia, {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
  const std::array<int, 3> rotation{kRoll, kPitch, kYaw};
  for (int i = 0; i < 3; ++i) {
    const std::string& key = diagonal[static_cast<std::size_t>(i)];
    const Field* f = values.Find(key);
    const bool needed = active[static_cast<std::size_t>(rotation[static_cast<std::size_t>(i)])];
    const std::string dof = kDofNames[static_cast<std::size_t>(rotation[static_cast<std::size_t>(i)])];
    double value = 0.0;
    if (f == nullptr) {
      if (needed) values.Missing(key, (radii ? "a radius of gyration [m]" : "a moment of inertia [kg m^2]") +
                                          std::string(" because ") + dof + " is an active dof");
    } else if (needed) {
      value = reader.Positive(*f);
    } else {
      value = reader.NonNegative(*f);
    }
    mass.inertia_about_cg(i, i) = radii ? mass.mass * value * value : value;
  }
  if (!radii) {
    // The tensor holds the products of inertia negated (rigid_body.hpp).
    const double ixy = values.Number("Ixy", 0.0);
    const double ixz = values.Number("Ixz", 0.0);
    const double iyz = values.Number("Iyz", 0.0);
    mass.inertia_about_cg(0, 1) = mass.inertia_about_cg(1, 0) = -ixy;
    mass.inertia_about_cg(0, 2) = mass.inertia_about_cg(2, 0) = -ixz;
    mass.inertia_about_cg(1, 2) = mass.inertia_about_cg(2, 1) = -iyz;
  }
  return mass;
}

// One term in the short or long form, still in the file's (possibly non-dimensional) values.
HydroTerm ReadTerm(const Reader& reader, const Field& field) {
  const std::string name = field.key_node.Scalar();
  HydroTerm term;
  try {
    // FromName parses the name and an optional speed-power suffix (Z0_U0).
    term = HydroTerm::FromName(name, 0.0);
  } catch (const InputError& e) {
    std::string message = EscapeForMessage(e.what());
    const std::string prefix = "coefficient name '" + name + "': expected ";
    if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
    yaml::Fail(reader.path(), PositionOf(field.key_node.Mark()), field.key, message, Quoted(name));
  }
  term.basis.clear();
  term.coefficients.clear();
  if (!field.value.IsMap()) {
    term.basis = {ConditionBasis{}};
    term.coefficients = {reader.Number(field, "a number or a mapping with value or coefficients")};
    return term;
  }
  const Mapping map(reader, field,
                    {"value", "standard_error", "coefficients", "standard_errors", "origin",
                     "source", "U_power"});
  const Field* given = map.OneOf("value", "coefficients", true, "the coefficient's value");
  if (given->key_node.Scalar() == "value") {
    term.basis = {ConditionBasis{}};
    term.coefficients = {reader.Number(*given)};
    if (const Field* s = map.Find("standard_errors")) {
      reader.Fail(*s, "standard_error with value (standard_errors goes with coefficients)",
                  "standard_errors");
    }
    if (const Field* s = map.Find("standard_error")) term.standard_errors = {reader.NonNegative(*s)};
  } else {
    if (const Field* s = map.Find("standard_error")) {
      reader.Fail(*s, "standard_errors with coefficients (standard_error goes with value)",
                  "standard_error");
    }
    const Mapping coefficients(reader, *given);
    if (coefficients.entries().empty()) reader.Fail(*given, "at least one coefficient");
    std::vector<std::string> names;
    for (const auto& entry : coefficients.entries()) {
      ConditionBasis basis;
      try {
        basis = ConditionBasis::Parse(entry.key_node.Scalar());
      } catch (const InputError& e) {
        yaml::Fail(reader.path(), PositionOf(entry.key_node.Mark()), entry.key,
                     "a condition basis ('1' or a product of dU, dT, dtheta with optional ^n)",
                     Quoted(entry.key_node.Scalar()));
      }
      if (std::find(term.basis.begin(), term.basis.end(), basis) != term.basis.end()) {
        yaml::Fail(reader.path(), PositionOf(entry.key_node.Mark()), entry.key,
                     "each condition basis once", Quoted(entry.key_node.Scalar()) + ", which is '" +
                                                      basis.Name() + "' again");
      }
      term.basis.push_back(basis);
      term.coefficients.push_back(reader.Number(entry));
      names.push_back(entry.key_node.Scalar());
    }
    if (const Field* s = map.Find("standard_errors")) {
      const Mapping errors(reader, *s, names);
      term.standard_errors.assign(names.size(), 0.0);
      for (std::size_t i = 0; i < names.size(); ++i) {
        term.standard_errors[i] = reader.NonNegative(errors.Get(
            names[i], "a standard error for each coefficient (keys " + JoinNames(names, ", ") + ")"));
      }
    }
  }
  if (const Field* origin = map.Find("origin")) {
    constexpr std::array<TermOrigin, 3> kOrigins = {TermOrigin::kFitted, TermOrigin::kEstimated,
                                                    TermOrigin::kPublished};
    term.origin = kOrigins[reader.Choice(*origin, {"fitted", "estimated", "published"})];
  }
  term.source = map.Text("source", "");
  if (const Field* power = map.Find("U_power")) term.speed_power = reader.Integer(*power);
  return term;
}

HydroModel ReadHullMap(const Reader& reader, const Mapping& map, const Particulars& particulars);

HydroModel ReadHull(const Reader& reader, const Field* field, const Particulars& particulars) {
  if (field == nullptr) {
    ReferenceCondition reference;
    reference.draught = particulars.draught;
    if (particulars.service_speed > 0.0) reference.speed = particulars.service_speed;
    return HydroModel(reference, {});
  }
  const Mapping map(reader, *field, {"nondimensional", "reference", "surge_variable", "speed_basis", "terms"});
  return ReadHullMap(reader, map, particulars);
}

// The term list's keys (nondimensional, reference, surge_variable, terms) in `map`.
HydroModel ReadHullMap(const Reader& reader, const Mapping& map, const Particulars& particulars) {
  ReferenceCondition reference;
  reference.draught = particulars.draught;
  if (particulars.service_speed > 0.0) reference.speed = particulars.service_speed;
  std::size_t nondimensional = 0;
  const Field* nondimensional_field = map.Find("nondimensional");
  if (nondimensional_field != nullptr) {
    nondimensional = reader.Choice(*nondimensional_field, {"none", "prime", "mmg_Ld"});
  }
  bool speed_given = particulars.service_speed > 0.0;
  if (const Field* f = map.Find("reference")) {
    const Mapping ref(reader, *f, {"U_mps", "draught_m", "trim_deg"});
    if (const Field* u = ref.Find("U_mps")) {
      reference.speed = reader.Positive(*u);
      speed_given = true;
    }
    reference.draught = ref.Positive("draught_m", reference.draught);
    reference.trim = DegToRad(ref.Number("trim_deg", 0.0));
  }
  auto require_speed = [&](const Field& at, const std::string& why) {
    if (speed_given) return;
    yaml::Fail(reader.path(), at.Where(), map.Join("reference.U_mps"),
                 "a reference speed (or particulars.service_speed_mps) because " + why,
                 "neither");
  };
  if (nondimensional != 0) {
    require_speed(*nondimensional_field, "the values are non-dimensional");
  }
  if (const Field* f = map.Find("surge_variable")) {
    reference.surge_is_perturbation = reader.Choice(*f, {"total", "perturbation"}) == 1;
    // u - U_ref with the struct's placeholder U_ref would be no one's perturbation.
    if (reference.surge_is_perturbation) {
      require_speed(*f, "u in the terms is the surge perturbation u - U_ref");
    }
  }

  if (const Field* f = map.Find("speed_basis")) {
    reference.speed_basis = reader.Choice(*f, {"total", "carriage"}) == 1 ? SpeedBasis::kCarriage : SpeedBasis::kTotal;
  }

  // A term's own key, so that an error about the whole term points at its name.
  auto key_of = [](const Field& entry) { return Field{entry.key, entry.key_node, YAML::Node()}; };
  std::vector<HydroTerm> terms;
  if (const Field* f = map.Find("terms")) {
    const Mapping list(reader, *f);
    for (const auto& entry : list.entries()) {
      HydroTerm term = ReadTerm(reader, entry);
      for (const auto& b : term.basis) {
        if (b.speed != 0) require_speed(key_of(entry), "term " + term.name + " depends on dU");
      }
      if (nondimensional != 0) {
        if (term.speed_power != PrimeSpeedPower(term.monomial)) {
          const Mapping long_form(reader, entry);
          reader.Fail(*long_form.Find("U_power"),
                      "the prime speed power " + std::to_string(PrimeSpeedPower(term.monomial)) +
                          " of " + term.name + " because the values are non-dimensional");
        }
        const NonDimensionalBasis basis =
            nondimensional == 1
                ? NonDimensionalBasis::Prime(particulars.length, reference.speed, particulars.rho)
                : NonDimensionalBasis::MmgLd(particulars.length, particulars.draught,
                                             reference.speed, particulars.rho);
        const double factor = DimensionalFactor(term, basis);
        for (double& c : term.coefficients) c *= factor;
        for (double& s : term.standard_errors) s *= factor;
      }
      terms.push_back(std::move(term));
    }
  }
  return HydroModel(reference, std::move(terms));
}

std::unique_ptr<ForceModule> ReadRestoring(const Reader& reader, const Field* field, const Field& report_at,
                                           const std::array<bool, 6>& active) {
  HydrostaticRestoring restoring;
  const std::vector<std::string> hydrostatic_keys = {"waterplane_area_m2", "GM_T_m", "GM_L_m",
                                                     "equilibrium_trim_deg"};
  std::optional<Mapping> map;
  if (field != nullptr) {
    map.emplace(reader, *field,
                std::vector<std::string>{"model", "waterplane_area_m2", "GM_T_m", "GM_L_m",
                                         "equilibrium_trim_deg"});
    if (const Field* model = map->Find("model")) {
      if (reader.Choice(*model, {"hydrostatic", "fitted"}) == 1) {
        for (const auto& key : hydrostatic_keys) {
          if (const Field* f = map->Find(key)) {
            yaml::Fail(reader.path(), PositionOf(f->key_node.Mark()), f->key,
                         "only model, since the fitted model takes restoring from the terms",
                         "hydrostatic key " + Quoted(key));
          }
        }
        return std::make_unique<Weight>();
      }
    }
    restoring.waterplane_area = map->NonNegative("waterplane_area_m2", 0.0);
    restoring.gm_transverse = map->Number("GM_T_m", 0.0);
    restoring.gm_longitudinal = map->Number("GM_L_m", 0.0);
    restoring.equilibrium_trim = DegToRad(map->Number("equilibrium_trim_deg", 0.0));
  }
  const std::array<std::pair<int, std::string>, 3> needs = {
      std::pair<int, std::string>{kHeave, "waterplane_area_m2"}, {kRoll, "GM_T_m"},
      {kPitch, "GM_L_m"}};
  for (const auto& [dof, key] : needs) {
    if (!active[static_cast<std::size_t>(dof)]) continue;
    const std::string why = std::string(" because ") + kDofNames[static_cast<std::size_t>(dof)] +
                            " is an active dof (give it or freeze the dof)";
    if (!map || !map->Has(key)) {
      const Field& at = map ? map->field() : report_at;
      yaml::Fail(reader.path(), map ? PositionOf(at.value.Mark()) : at.Where(),
                   "restoring." + key, "a value" + why, "no such key");
    }
    if (dof == kHeave && !(restoring.waterplane_area > 0.0)) {
      reader.Fail(*map->Find(key), "a positive waterplane area" + why);
    }
  }
  return std::make_unique<HydrostaticRestoring>(restoring);
}

SteeringGear ReadSteering(const Reader& reader, const Field& field) {
  const Mapping map(reader, field, {"max_angle_deg", "max_rate_deg_per_s"});
  SteeringGear s;
  const Field& angle = map.Get("max_angle_deg", "the maximum rudder or nozzle angle [deg]");
  const double angle_deg = reader.Number(angle, "an angle in (0, 90] degrees");
  if (!(angle_deg > 0.0 && angle_deg <= 90.0)) reader.Fail(angle, "an angle in (0, 90] degrees");
  s.max_angle = DegToRad(angle_deg);
  s.max_rate = DegToRad(
      reader.Positive(map.Get("max_rate_deg_per_s", "the maximum steering rate [deg/s]")));
  return s;
}

// ---------------------------------------------------------------------------------------
// The `forces:` list: modules by name, each entry's keys from the module's parameter list.

constexpr const char* kTermListKeys[] = {"nondimensional", "reference", "surge_variable", "speed_basis", "terms"};

// Collects the keys a module declares (VisitParameters).
class KeyCollector : public ParameterVisitor {
 public:
  std::vector<std::string> keys;
  void Number(const NumberParameter& p, double&) override {
    keys.emplace_back(p.key);
    if (p.alternative != nullptr) keys.emplace_back(p.alternative);
  }
  void Vector3(const char* key, const char*, bool, Eigen::Vector3d&) override { keys.emplace_back(key); }
  void Numbers(const char* key, const char*, bool, std::vector<double>&) override { keys.emplace_back(key); }
  void ModuleReference(const char* key, const char*, std::string&) override { keys.emplace_back(key); }
  void Choice(const char* key, const std::vector<std::string>&, int&) override { keys.emplace_back(key); }
  void TermList(HydroModel&) override {
    for (const char* k : kTermListKeys) keys.emplace_back(k);
  }
  void Path(const char* key, const char*, bool, std::string&) override { keys.emplace_back(key); }
};

// Reads a module's parameters from its entry.
class EntryReader : public ParameterVisitor {
 public:
  EntryReader(const Reader& reader, const Mapping& map, const Vessel& vessel) : reader_(reader), map_(map), vessel_(vessel) {}

  void Number(const NumberParameter& p, double& value) override {
    const Field* f = p.alternative != nullptr ? map_.OneOf(p.key, p.alternative, p.required, p.what) : map_.Find(p.key);
    if (f == nullptr) {
      if (p.required) map_.Missing(p.key, p.what);
      return;
    }
    double v = 0.0;
    switch (p.rule) {
      case ParameterRule::kAny: v = reader_.Number(*f); break;
      case ParameterRule::kPositive: v = reader_.Positive(*f); break;
      case ParameterRule::kNonNegative: v = reader_.NonNegative(*f); break;
      case ParameterRule::kBelowOne: v = reader_.BelowOne(*f); break;
    }
    if (p.alternative != nullptr && f->key_node.Scalar() == p.alternative) v = p.from_alternative(v);
    value = p.degrees ? DegToRad(v) : v;
  }
  void Vector3(const char* key, const char* what, bool required, Eigen::Vector3d& value) override {
    if (const Field* f = required ? &map_.Get(key, what) : map_.Find(key)) value = reader_.Vector3(*f);
  }
  void Numbers(const char* key, const char* what, bool required, std::vector<double>& values) override {
    if (const Field* f = required ? &map_.Get(key, what) : map_.Find(key)) values = reader_.Numbers(*f);
  }
  void ModuleReference(const char* key, const char* model, std::string& module) override {
    const Field* f = map_.Find(key);
    if (f == nullptr) return;
    const std::string name = reader_.Text(*f);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < vessel_.forces.size(); ++i) {
      if (vessel_.forces[i].model() == model) names.push_back(vessel_.forces[i].name());
    }
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      reader_.Fail(*f,
                   names.empty() ? "the name of an earlier module of model " + std::string(model) + " (there is none)"
                                 : "the name of an earlier module of model " + std::string(model) + " (" +
                                       JoinNames(names, ", ") + ")",
                   Quoted(name) + Suggestion(name, names));
    }
    module = name;
  }
  void Choice(const char* key, const std::vector<std::string>& choices, int& value) override {
    if (const Field* f = map_.Find(key)) value = static_cast<int>(reader_.Choice(*f, choices));
  }
  void TermList(HydroModel& model) override { model = ReadHullMap(reader_, map_, vessel_.particulars); }
  void Path(const char* key, const char* what, bool required, std::string& path) override {
    const Field* f = required ? &map_.Get(key, what) : map_.Find(key);
    if (f == nullptr) return;
    const std::string text = reader_.Text(*f);
    if (text.empty()) reader_.Fail(*f, "a file path", "an empty text");
    std::filesystem::path p(text);
    if (p.is_relative()) p = std::filesystem::path(reader_.path()).parent_path() / p;
    path = std::filesystem::absolute(p).lexically_normal().string();
  }

 private:
  const Reader& reader_;
  const Mapping& map_;
  const Vessel& vessel_;
};

// The keys an entry for `module` may hold: `head` (model, name), then the module's own.
std::vector<std::string> ModuleKeys(const ForceModule& module, std::vector<std::string> head) {
  KeyCollector collector;
  module.VisitParameters(collector);
  head.insert(head.end(), collector.keys.begin(), collector.keys.end());
  return head;
}

// Reads `module`'s parameters from its entry `map`, as its VisitParameters declares them.
void ReadModuleParameters(const Reader& reader, const Mapping& map, const Vessel& vessel, ForceModule& module) {
  EntryReader entry(reader, map, vessel);
  module.VisitParameters(entry);
}

void CheckModuleName(const Reader& reader, const Field& at, const Vessel& vessel, const std::string& name) {
  if (!IsModuleName(name)) {
    reader.Fail(at, "a module name (not empty, without '.', ',', '=' or a control character, no space at either end)", Quoted(name));
  }
  if (vessel.forces.Find(name) != nullptr) {
    reader.Fail(at, "a name no other force module has (give each module its own name:)", Quoted(name) + " again");
  }
}

void ReadForces(const Reader& reader, const Field& field, Vessel* vessel) {
  for (const auto& item : reader.Items(field, "a sequence of force modules, each with model: and its keys")) {
    const Mapping head(reader, item);
    const Field& model_field = head.Get("model", "the module's model (" + JoinNames(RegisteredForceModels(), ", ") + ")");
    const std::string model = reader.Text(model_field);
    std::unique_ptr<ForceModule> module = CreateForceModule(model);
    if (module == nullptr) {
      const auto models = RegisteredForceModels();
      reader.Fail(model_field, "one of " + JoinNames(models, ", "), Quoted(model) + Suggestion(model, models));
    }
    const Mapping map(reader, item, ModuleKeys(*module, {"model", "name"}));
    if (const Field* name = map.Find("name")) module->set_name(reader.Text(*name));
    CheckModuleName(reader, map.Find("name") != nullptr ? *map.Find("name") : model_field, *vessel, module->name());
    ReadModuleParameters(reader, map, *vessel, *module);
    if (const auto problem = module->Check(*vessel)) {
      const Field* at = map.Find(problem->key);
      if (at != nullptr) reader.Fail(*at, problem->expected);
      map.Missing(problem->key, problem->expected);
    }
    vessel->forces.Add(std::move(module));
  }
}

// The sections of the earlier layout (hull, added_mass_coriolis, restoring, damping,
// propellers, rudders, waterjets) as the module list they describe: the term list named
// hull, the MMG added-mass Coriolis terms, restoring (hydrostatic or the weight), damping,
// then the propellers, rudders and waterjets in file order.
void ReadSectionLayout(const Reader& reader, const Mapping& map, const Field& document, const Field* dofs,
                       Vessel* vessel) {
  HullTermList hull;
  hull.set_name(HullTermList::kDefaultName);
  hull.hydro = ReadHull(reader, map.Find("hull"), vessel->particulars);
  vessel->forces.Add(std::move(hull));
  if (const Field* f = map.Find("added_mass_coriolis")) {
    if (reader.Choice(*f, {"none", "mmg_surge_sway"}) == 1) {
      MmgAddedMassCoriolis coriolis;
      coriolis.set_name(MmgAddedMassCoriolis::kDefaultName);
      vessel->forces.Add(std::move(coriolis));
    }
  }
  std::unique_ptr<ForceModule> restoring =
      ReadRestoring(reader, map.Find("restoring"), dofs != nullptr ? *dofs : document, vessel->active_dofs);
  restoring->set_name(HydrostaticRestoring::kDefaultName);
  vessel->forces.Add(std::move(restoring));
  LinearDamping damping;
  if (const Field* f = map.Find("damping")) {
    ReadModuleParameters(reader, Mapping(reader, *f, ModuleKeys(damping, {})), *vessel, damping);
  }
  damping.set_name(LinearDamping::kDefaultName);
  vessel->forces.Add(std::move(damping));
  // Appendages: their names, unique among all modules (an unnamed second rudder is rudder_2).
  auto unique_name = [&](const Field& item, ForceModule& module, const char* what) {
    const Mapping entry(reader, item);
    const Field* at = entry.Find("name");
    if (vessel->forces.Find(module.name()) == nullptr) return;
    if (at != nullptr) {
      const bool same_model = vessel->forces.Find(module.name())->model() == module.model();
      reader.Fail(*at, std::string("a name not used by another ") + (same_model ? what : "force module"), Quoted(module.name()));
    }
    const std::string base = module.name();
    for (int k = 2;; ++k) {
      const std::string candidate = base + "_" + std::to_string(k);
      if (vessel->forces.Find(candidate) == nullptr) {
        module.set_name(candidate);
        return;
      }
    }
  };
  // Each entry holds its module's keys (VisitParameters) and a name; `before` checks what the
  // module's keys cannot (a rudder's propeller among the file's propellers).
  auto read_items = [&]<class Module>(const char* section, const char* what, const Module& blank, auto before) {
    const Field* f = map.Find(section);
    if (f == nullptr) return;
    for (const auto& item : reader.Items(*f, std::string("a sequence of ") + section)) {
      const Mapping entry(reader, item, ModuleKeys(blank, {"name"}));
      Module m = blank;
      m.set_name(entry.Text("name", Module::kDefaultName));
      before(entry);
      ReadModuleParameters(reader, entry, *vessel, m);
      unique_name(item, m, what);
      vessel->forces.Add(std::move(m));
    }
  };
  read_items("propellers", "propeller", Propeller{}, [](const Mapping&) {});
  read_items("rudders", "rudder", Rudder{}, [&](const Mapping& entry) {
    const Field* f = entry.Find("propeller");
    if (f == nullptr) return;
    const std::string name = reader.Text(*f);
    std::vector<std::string> names;
    for (const Propeller* p : vessel->forces.All<Propeller>()) names.push_back(p->name());
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      reader.Fail(*f,
                  names.empty() ? std::string("no propeller reference (the file has no propellers)")
                                : "the name of a propeller (" + JoinNames(names, ", ") + ")",
                  Quoted(name) + Suggestion(name, names));
    }
  });
  read_items("waterjets", "waterjet", Waterjet{}, [](const Mapping&) {});
}

Vessel ReadVessel(const Reader& reader, const YAML::Node& root) {
  const Field document{"", YAML::Node(), root};
  if (!root.IsMap()) reader.Fail(document, "a mapping with the vessel's keys (name, particulars, mass, ...)");
  const Mapping map(reader, document,
                    {"name", "source", "particulars", "mass", "dofs", "added_mass_coriolis",
                     "rigid_body_coriolis", "hull", "restoring", "damping", "propellers",
                     "rudders", "waterjets", "forces", "steering"});
  Vessel vessel;
  vessel.file = reader.path();
  const Field& name = map.Get("name", "the vessel's name");
  vessel.name = reader.Text(name);
  if (vessel.name.empty()) reader.Fail(name, "a non-empty name");
  vessel.source = map.Text("source", "");
  vessel.particulars = ReadParticulars(reader, map.Get("particulars", "the main particulars"));
  const Field* dofs = map.Find("dofs");
  if (dofs != nullptr) vessel.active_dofs = ReadDofs(reader, *dofs);
  vessel.mass = ReadMass(reader, map.Get("mass", "the mass properties"), vessel.particulars,
                         vessel.active_dofs);
  if (const Field* f = map.Find("rigid_body_coriolis")) {
    vessel.rigid_body_coriolis_in_hull =
        reader.Choice(*f, {"explicit", "in_hull_coefficients"}) == 1;
  }
  if (const Field* forces = map.Find("forces")) {
    for (const char* section : {"hull", "added_mass_coriolis", "restoring", "damping", "propellers", "rudders", "waterjets"}) {
      if (const Field* f = map.Find(section)) {
        yaml::Fail(reader.path(), PositionOf(f->key_node.Mark()), f->key,
                   "the force modules in forces: only (a file has either forces: or the sections of the earlier layout)",
                   "section " + Quoted(section) + " as well");
      }
    }
    ReadForces(reader, *forces, &vessel);
  } else {
    ReadSectionLayout(reader, map, document, dofs, &vessel);
  }
  if (const Field* f = map.Find("steering")) {
    vessel.steering = ReadSteering(reader, *f);
  } else if (vessel.NeedsSteeringGear()) {
    map.Missing("steering", "the steering gear {max_angle_deg, max_rate_deg_per_s} because the "
                            "vessel has rudders or waterjets");
  }
  return vessel;
}

// ---------------------------------------------------------------------------------------
// Writing.

// Shortest decimal form that reads back to the same double.
std::string Format(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

// The shortest decimal of an angle in degrees that reads back (through DegToRad) to the very
// same radians, so that 30 deg is written "30" and not "29.999999999999996".
std::string FormatDegrees(double angle) {
  const double angle_deg = RadToDeg(angle);
  for (int precision = 1; precision <= 17; ++precision) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), angle_deg,
                                      std::chars_format::general, precision);
    double rounded = 0.0;
    std::from_chars(buffer.data(), result.ptr, rounded);
    // Written in the shortest form of the rounded value ("30", not "3e+01").
    const std::string text = Format(rounded);
    double parsed = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), parsed);
    if (DegToRad(parsed) == angle) return text;
  }
  return Format(angle_deg);
}

// A product of inertia for the file: the tensor entry negated, without writing "-0".
std::string FormatProduct(double tensor_entry) {
  return Format(tensor_entry == 0.0 ? 0.0 : -tensor_entry);
}

void EmitVector(YAML::Emitter& out, const std::string& key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << Format(v.x())
      << Format(v.y()) << Format(v.z()) << YAML::EndSeq;
}

void EmitNumber(YAML::Emitter& out, const std::string& key, double value) {
  out << YAML::Key << key << YAML::Value << Format(value);
}

void EmitText(YAML::Emitter& out, const std::string& key, const std::string& text) {
  out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << text;
}

void EmitTerm(YAML::Emitter& out, const HydroTerm& term) {
  out << YAML::Key << term.name << YAML::Value;
  const bool plain = term.basis.size() == 1 && term.basis[0] == ConditionBasis{} &&
                     term.coefficients.size() == 1 && term.standard_errors.empty() &&
                     term.origin == TermOrigin::kPublished && term.source.empty() &&
                     term.speed_power == PrimeSpeedPower(term.monomial);
  if (plain) {
    out << Format(term.coefficients[0]);
    return;
  }
  out << YAML::Flow << YAML::BeginMap;
  if (term.basis.size() == 1 && term.basis[0] == ConditionBasis{}) {
    EmitNumber(out, "value", term.coefficients.at(0));
    if (!term.standard_errors.empty()) EmitNumber(out, "standard_error", term.standard_errors.at(0));
  } else {
    out << YAML::Key << "coefficients" << YAML::Value << YAML::BeginMap;
    for (std::size_t b = 0; b < term.basis.size(); ++b) {
      out << YAML::Key << YAML::DoubleQuoted << term.basis[b].Name() << YAML::Value
          << Format(term.coefficients.at(b));
    }
    out << YAML::EndMap;
    if (!term.standard_errors.empty()) {
      out << YAML::Key << "standard_errors" << YAML::Value << YAML::BeginMap;
      for (std::size_t b = 0; b < term.basis.size(); ++b) {
        out << YAML::Key << YAML::DoubleQuoted << term.basis[b].Name() << YAML::Value
            << Format(term.standard_errors.at(b));
      }
      out << YAML::EndMap;
    }
  }
  static const char* const kOriginNames[] = {"fitted", "estimated", "published"};
  out << YAML::Key << "origin" << YAML::Value << kOriginNames[static_cast<int>(term.origin)];
  if (!term.source.empty()) EmitText(out, "source", term.source);
  if (term.speed_power != PrimeSpeedPower(term.monomial)) {
    out << YAML::Key << "U_power" << YAML::Value << std::to_string(term.speed_power);
  }
  out << YAML::EndMap;
}

// Writes a module's parameters, in the order it lists them: numbers as shortest round-trip
// decimals (angles in degrees that convert back to the same radians), the term list
// dimensional (`nondimensional: none`), the short form for terms that need no long form.
class EntryWriter : public ParameterVisitor {
 public:
  explicit EntryWriter(YAML::Emitter& out) : out_(out) {}
  void Number(const NumberParameter& p, double& value) override {
    if (p.degrees) {
      out_ << YAML::Key << p.key << YAML::Value << FormatDegrees(value);
    } else {
      EmitNumber(out_, p.key, value);
    }
  }
  void Vector3(const char* key, const char*, bool, Eigen::Vector3d& value) override { EmitVector(out_, key, value); }
  void Numbers(const char* key, const char*, bool, std::vector<double>& values) override {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double v : values) out_ << Format(v);
    out_ << YAML::EndSeq;
  }
  void ModuleReference(const char* key, const char*, std::string& module) override {
    if (!module.empty()) EmitText(out_, key, module);
  }
  void Choice(const char* key, const std::vector<std::string>& choices, int& value) override {
    out_ << YAML::Key << key << YAML::Value << choices.at(static_cast<std::size_t>(value));
  }
  void Path(const char* key, const char*, bool, std::string& path) override {
    if (!path.empty()) EmitText(out_, key, path);
  }
  void TermList(HydroModel& model) override {
    const ReferenceCondition& reference = model.reference();
    out_ << YAML::Key << "nondimensional" << YAML::Value << "none";
    out_ << YAML::Key << "reference" << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitNumber(out_, "U_mps", reference.speed);
    EmitNumber(out_, "draught_m", reference.draught);
    out_ << YAML::Key << "trim_deg" << YAML::Value << FormatDegrees(reference.trim);
    out_ << YAML::EndMap;
    out_ << YAML::Key << "surge_variable" << YAML::Value << (reference.surge_is_perturbation ? "perturbation" : "total");
    out_ << YAML::Key << "speed_basis" << YAML::Value << (reference.speed_basis == SpeedBasis::kCarriage ? "carriage" : "total");
    if (!model.terms().empty()) {
      out_ << YAML::Key << "terms" << YAML::Value << YAML::BeginMap;
      for (const auto& term : model.terms()) EmitTerm(out_, term);
      out_ << YAML::EndMap;
    }
  }

 private:
  YAML::Emitter& out_;
};

}  // namespace

Vessel ParseVesselYaml(const std::string& text, const std::string& path_for_messages) {
  const Reader reader(path_for_messages);
  const YAML::Node document = yaml::LoadSingleDocument(text, path_for_messages, "a YAML mapping describing a vessel");
  try {
    return ReadVessel(reader, document);
  } catch (const YAML::Exception& e) {
    // Typed access above checks every node first; this only guards against the unforeseen.
    Fail(path_for_messages, PositionOf(e.mark), "", "a readable vessel description",
         "an error (" + EscapeForMessage(e.msg) + ")");
  }
}

Vessel LoadVesselFile(const std::string& path) {
  return ParseVesselYaml(yaml::ReadWholeFile(path, "vessel file"), path);
}

std::string VesselToYaml(const Vessel& vessel) {
  YAML::Emitter out;
  out << YAML::Comment("Vessel file written by libsim::VesselToYaml: SI values, angles in degrees")
      << YAML::Newline;
  out << YAML::BeginMap;
  EmitText(out, "name", vessel.name);
  if (!vessel.source.empty()) EmitText(out, "source", vessel.source);

  const Particulars& p = vessel.particulars;
  out << YAML::Key << "particulars" << YAML::Value << YAML::BeginMap;
  EmitNumber(out, "Lpp_m", p.length);
  EmitNumber(out, "beam_m", p.beam);
  EmitNumber(out, "draught_m", p.draught);
  EmitNumber(out, "displacement_m3", p.displacement_volume);
  EmitNumber(out, "rho_kgpm3", p.rho);
  EmitNumber(out, "cor_above_baseline_m", p.cor_above_baseline);
  if (p.service_speed != 0.0) EmitNumber(out, "service_speed_mps", p.service_speed);
  out << YAML::EndMap;

  const MassProperties& m = vessel.mass;
  out << YAML::Key << "mass" << YAML::Value << YAML::BeginMap;
  EmitNumber(out, "mass_kg", m.mass);
  EmitVector(out, "cg_from_cor_m", m.cg_from_cor);
  out << YAML::Key << "inertia_kgm2" << YAML::Value << YAML::Flow << YAML::BeginMap;
  EmitNumber(out, "Ixx", m.inertia_about_cg(0, 0));
  EmitNumber(out, "Iyy", m.inertia_about_cg(1, 1));
  EmitNumber(out, "Izz", m.inertia_about_cg(2, 2));
  out << YAML::Key << "Ixy" << YAML::Value << FormatProduct(m.inertia_about_cg(0, 1));
  out << YAML::Key << "Ixz" << YAML::Value << FormatProduct(m.inertia_about_cg(0, 2));
  out << YAML::Key << "Iyz" << YAML::Value << FormatProduct(m.inertia_about_cg(1, 2));
  out << YAML::EndMap << YAML::EndMap;

  out << YAML::Key << "dofs" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (std::size_t i = 0; i < 6; ++i) {
    if (vessel.active_dofs[i]) out << kDofNames[i];
  }
  out << YAML::EndSeq;
  out << YAML::Key << "rigid_body_coriolis" << YAML::Value
      << (vessel.rigid_body_coriolis_in_hull ? "in_hull_coefficients" : "explicit");

  out << YAML::Key << "forces" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < vessel.forces.size(); ++i) {
    const ForceModule& module = vessel.forces[i];
    out << YAML::BeginMap;
    out << YAML::Key << "model" << YAML::Value << std::string(module.model());
    EmitText(out, "name", module.name());
    EntryWriter writer(out);
    module.VisitParameters(writer);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  const bool steered = vessel.NeedsSteeringGear();
  if (steered || vessel.steering.max_angle != 0.0 || vessel.steering.max_rate != 0.0) {
    out << YAML::Key << "steering" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "max_angle_deg" << YAML::Value << FormatDegrees(vessel.steering.max_angle);
    out << YAML::Key << "max_rate_deg_per_s" << YAML::Value << FormatDegrees(vessel.steering.max_rate);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace libsim
