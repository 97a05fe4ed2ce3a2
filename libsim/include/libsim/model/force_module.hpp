#pragma once
// Force modules: one interface for every contribution to the generalized force on the craft
// (DESIGN.md section 5), so that a new piece of physics (a strip-theory hull, waves, a
// momentum waterjet) is one module instead of edits in eight places.
//
// A vessel holds an ordered list of modules (Vessel::forces), created by name from the
// vessel file in file order (`forces:`, each entry with `model:` and its keys; vessel_io.hpp).
// A module is constant data, the model; everything a run changes lives in the workspace that
// Dynamics (dynamics.hpp) keeps for each module, in the manner of Pinocchio's Model and Data
// and Drake's System and Context. At each evaluation a module receives
//
//   * the time and the full 12-state (core/state.hpp), with the kinematics derived from it
//     once for all modules (BodyKinematics),
//   * the named controls by slot: the steering angle of the gear, propeller rates, waterjet
//     thrusts (a module declares its own controls when it is bound),
//   * the environment (calm water now; a wave field later),
//   * what earlier modules published (a propeller's inflow for the rudder behind it), and the
//     acceleration-proportional terms they added,
//
// and returns its generalized force at the COR in body axes (without acceleration terms) and,
// when it has acceleration-proportional terms, its 6 x 6 contribution A to the mass matrix
// (its force on the craft is then F - A nu_dot). It declares whether it acts in captive mode
// (the virtual tank and the fitter see the water's forces on a model held on an imposed
// motion, not the weight or the simulator's damping), and lists its parameters once
// (VisitParameters): the vessel file's reader and writer, the named parameters of sweeps,
// calibration and Monte Carlo studies (`<module>.<key>`, vessel_parameters.hpp), the force
// breakdown and the time-series columns all come from the module list and that one list.
//
// Adding a module: a struct deriving from ForceModuleBase<YourModule> in one header, its
// Bind, Evaluate and VisitParameters in one source file, and one registration line
// (RegisterForceModel<YourModule>(), or a ForceModelRegistration object at namespace scope).

#include <Eigen/Core>

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "libsim/core/conventions.hpp"
#include "libsim/core/state.hpp"
#include "libsim/model/hydro_model.hpp"

namespace libsim {

struct Vessel;
namespace strip {
class WaveField;
}

/// Slot of the steering gear's angle [rad] among the controls (one for all rudders and
/// nozzles; > 0 turns the craft to starboard).
inline constexpr int kSteeringControl = 0;

/// The water around the craft.
struct Environment {
  double rho = 1000.0;        ///< water density [kg/m^3]
  double gravity = kGravity;  ///< [m/s^2]
  /// The wave field, or nullptr for calm water (the only case the simulator runs today).
  const strip::WaveField* waves = nullptr;
};

/// Kinds of named controls.
enum class ControlKind {
  kSteeringAngle,  ///< [rad], > 0 turns the craft to starboard (conventions.hpp)
  kRate,           ///< a propeller rate [rev/s]
  kThrust,         ///< a gross thrust [N]
};

/// Kinematics of one state, computed once per evaluation and shared by the modules: the
/// sines and cosines of the Euler angles, the rotation R_nb (conventions.hpp) and the speed.
class BodyKinematics {
 public:
  explicit BodyKinematics(const Vector12& state);

  const Vector12& state() const { return state_; }
  /// R_nb: earth components from body components, v_n = R_nb v_b.
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  /// The earth's down direction in body axes, R_nb^T e_z (the third row of R_nb).
  Eigen::Vector3d DownInBody() const { return rotation_.row(2).transpose(); }
  double cos_phi() const { return cos_phi_; }
  double sin_phi() const { return sin_phi_; }
  double cos_theta() const { return cos_theta_; }
  double sin_theta() const { return sin_theta_; }
  /// |(u, v)| [m/s], the speed in the body's horizontal plane.
  double planar_speed() const { return planar_speed_; }
  /// beta = atan2(-v, u) [rad] (ITTC), computed on first use.
  double drift() const;
  /// T(Theta): Euler-angle rates from body rates (conventions.hpp, EulerRateFromBodyRate);
  /// throws std::domain_error at theta = +-90 deg.
  Eigen::Matrix3d EulerRate() const;

 private:
  const Vector12& state_;
  double cos_phi_, sin_phi_, cos_theta_, sin_theta_;
  Eigen::Matrix3d rotation_;
  double planar_speed_;
  mutable bool drift_known_ = false;
  mutable double drift_ = 0.0;
};

/// sin and cos of one angle, computed again only when the angle changes (compared bit for
/// bit, so -0 and NaN are kept as they are). A turn or a spiral point holds its rudder angle
/// for hundreds of evaluations. One per workspace (not shared between threads).
class SineCosineCache {
 public:
  struct Value {
    double sin = 0.0;  ///< std::sin of the angle
    double cos = 1.0;  ///< std::cos of the angle
  };
  /// sin and cos of `angle` [rad], as std::sin and std::cos give them.
  const Value& At(double angle) {
    if (std::bit_cast<std::uint64_t>(angle) != angle_bits_) {
      angle_bits_ = std::bit_cast<std::uint64_t>(angle);
      value_ = {std::sin(angle), std::cos(angle)};
    }
    return value_;
  }

 private:
  std::uint64_t angle_bits_ = 0;  // +0, whose sine and cosine value_ holds
  Value value_;
};

/// Everything a module sees at one evaluation. Read-only except `published` (and the cache
/// behind SteeringSineCosine, which only keeps what it computes).
struct ForceContext {
  double t = 0.0;                                 ///< [s]
  const BodyKinematics* kinematics = nullptr;     ///< of the state (state() gives the 12-state)
  /// The condition the term-list coefficients are evaluated at (hydro_model.hpp): in free
  /// running T = T_design + z and theta the pitch angle; in captive mode the values the model
  /// is held at.
  HydroCondition condition;
  const double* controls = nullptr;               ///< by slot (BindContext::SteeringControl, AddControl)
  double approach_speed = 0.0;                    ///< [m/s] the speed the propulsion set point refers to
  const Environment* environment = nullptr;
  /// By slot: earlier modules' published values to read, this module's own to write.
  double* published = nullptr;
  /// The acceleration-proportional terms that earlier modules added to the mass matrix.
  const Matrix6* added_mass = nullptr;
  /// Captive mode: the imposed body accelerations nu_dot; nullptr in free running.
  const Vector6* imposed_accelerations = nullptr;
  /// Captive mode: the carriage speed U_c [m/s] (HydroMotion::carriage_speed); 0 in free running.
  double carriage_speed = 0.0;

  const Vector12& state() const { return kinematics->state(); }
  /// nu = (u, v, w, p, q, r) at the COR, body axes.
  Eigen::Ref<const Vector6> nu() const { return kinematics->state().segment<6>(kNu); }
  double control(int slot) const { return controls[slot]; }
  /// The steering gear's angle [rad].
  double steering() const { return controls[kSteeringControl]; }
  /// Its sine and cosine, shared by the modules that steer and kept from one evaluation to
  /// the next while the angle stays.
  SineCosineCache::Value SteeringSineCosine() const {
    if (steering_cache != nullptr) return steering_cache->At(steering());
    return {std::sin(steering()), std::cos(steering())};
  }
  /// Dynamics's cache for SteeringSineCosine (nullptr: computed at each call).
  SineCosineCache* steering_cache = nullptr;
};

/// The operating point a module may prepare for (Dynamics::SetPropulsion): the approach
/// speed and the total mass matrix M_RB + M_A in straight running at it (what the damping
/// coefficients b = 2 kappa sqrt((I + A) c) are taken at).
struct OperatingPoint {
  double approach_speed = 0.0;  ///< [m/s]
  Matrix6 mass_matrix = Matrix6::Zero();
};

/// Per-run state of one module (slots it was given, caches): what Pinocchio calls Data.
/// A module with none returns nullptr from Bind.
class ForceWorkspace {
 public:
  virtual ~ForceWorkspace() = default;
};

class ForceModule;

/// Given to each module when Dynamics binds the vessel: the vessel, the modules before it,
/// and the slots of controls and published values.
class BindContext {
 public:
  virtual ~BindContext() = default;
  virtual const Vessel& vessel() const = 0;
  /// Index of the module being bound in Vessel::forces.
  virtual std::size_t module_index() const = 0;
  /// The modules before this one, in order.
  virtual std::vector<const ForceModule*> EarlierModules() const = 0;
  /// Slot of the steering gear's angle [rad] (one for all rudders and nozzles).
  virtual int SteeringControl() = 0;
  /// Declares a control of this module, named "<module>.<quantity>", of `kind` with its
  /// value from the vessel file; 0 means "set for the approach speed" (Dynamics and the
  /// equilibrium solve it). `scale_per_speed` [value per m/s] is the order of the value
  /// needed at a speed (a propeller: 1 / D rev/s per m/s), used to bracket that solve.
  virtual int AddControl(const std::string& quantity, ControlKind kind, double value, double scale_per_speed) = 0;
  /// Declares a value this module publishes, named "<module>.<quantity>"; its slot starts at
  /// `initial` (a constant of the binding, such as a stiffness, stays there).
  virtual int Publish(const std::string& quantity, double initial = 0.0) = 0;
  /// Slot of `quantity` published by the earlier module `module`; throws InputError naming
  /// both modules when that module is not earlier in the list or does not publish it.
  virtual int Published(const std::string& module, const std::string& quantity) const = 0;
  /// Sum of the values (at bind) of `quantity` published by all earlier modules, 0 if none.
  virtual double SumPublished(const std::string& quantity) const = 0;
  /// The module adds acceleration-proportional terms to the mass matrix (Evaluate then gets
  /// a matrix to fill). Bit j of `varying_columns` (j = 0..5, the acceleration udot..rdot a
  /// column multiplies) says that column j of those terms may change from one evaluation to
  /// the next (with the state, the time, the controls or the waves); a column whose bit is
  /// clear must be the same at every evaluation while the module's parameters stay as they
  /// are. kAllMassColumns is always right; a narrower declaration lets Dynamics factorize the
  /// constant part of the mass matrix once and update it for the varying columns only.
  virtual void DeclareAddedMass(unsigned varying_columns) = 0;
  static constexpr unsigned kAllMassColumns = 0x3Fu;
};

/// Rules a number parameter obeys; the reader, the named-parameter setter and the messages
/// share them.
enum class ParameterRule {
  kAny,          ///< any finite number
  kPositive,     ///< > 0
  kNonNegative,  ///< >= 0
  kBelowOne,     ///< < 1 (fractions that enter as 1 - x)
};

/// One number parameter of a module.
struct NumberParameter {
  const char* key = "";         ///< file key with its unit: "area_m2", "equilibrium_trim_deg"
  const char* what = "";        ///< for messages: "the rudder area [m^2]"
  ParameterRule rule = ParameterRule::kAny;
  bool required = false;        ///< otherwise the module's current value is the default
  bool degrees = false;         ///< the key is in degrees, the module holds radians
  /// An alternative key in another unit (rate_rpm, aspect_ratio) and its conversion to the
  /// value of `key`; a file gives at most one of the two (exactly one when required).
  const char* alternative = nullptr;
  double (*from_alternative)(double) = nullptr;
};

/// Visits the parameters of a module, once each, in file order. One implementation per
/// module (ForceModule::VisitParameters) serves the reader (which sets them), the writer,
/// the named parameters and the checks.
class ParameterVisitor {
 public:
  virtual ~ParameterVisitor() = default;
  /// A number, SI in the module.
  virtual void Number(const NumberParameter& parameter, double& value) = 0;
  /// A position or other 3-vector [m], body axes from the COR.
  virtual void Vector3(const char* key, const char* what, bool required, Eigen::Vector3d& value) = 0;
  /// A list of at least one number (a polynomial's coefficients).
  virtual void Numbers(const char* key, const char* what, bool required, std::vector<double>& values) = 0;
  /// The name of an earlier module of model `model` ("" when not given).
  virtual void ModuleReference(const char* key, const char* model, std::string& module) = 0;
  /// One of `choices`, as its index.
  virtual void Choice(const char* key, const std::vector<std::string>& choices, int& value) = 0;
  /// The term list with its reference condition (hydro_model.hpp), under the keys
  /// nondimensional, reference, surge_variable and terms.
  virtual void TermList(HydroModel& model) = 0;
  /// A file the module reads (a strip-theory hull file). The vessel file's reader takes a
  /// relative path from the vessel file's folder and stores it absolute; the writer writes it
  /// as stored. Visitors of numbers ignore it (the default).
  virtual void Path(const char* key, const char* what, bool required, std::string& path) {
    static_cast<void>(key);
    static_cast<void>(what);
    static_cast<void>(required);
    static_cast<void>(path);
  }
};

/// A problem with a module's values that no single key's rule catches (a spring that an
/// active degree of freedom needs): the key to report it at and what was expected there.
struct ModuleProblem {
  std::string key;
  std::string expected;
};

/// The interface. Modules are value types: copyable through Clone, comparable through Equals.
class ForceModule {
 public:
  virtual ~ForceModule() = default;

  /// The model's name in the vessel file (`model: rudder`).
  virtual std::string_view model() const = 0;
  /// The instance's name, unique in a vessel: the module's force columns, its named
  /// parameters (`<name>.<key>`) and its published values carry it (IsModuleName).
  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  /// Whether the module acts on a model held on an imposed motion (captive mode): the water's
  /// forces and the appendages do; weight, restoring springs and the simulator's damping do not.
  virtual bool ActsInCaptiveMode() const = 0;
  /// Whether the module's force depends on the steering angle, and whether it needs the
  /// steering gear (a rudder or a nozzle does; a term list with delta terms steers without
  /// declaring a gear).
  virtual bool Steers() const { return false; }
  virtual bool RequiresSteeringGear() const { return Steers(); }
  /// The trim the craft is designed to run at, if this module defines one (the equilibrium
  /// trim of hydrostatic springs; the reference trim of a fitted term list); Dynamics starts
  /// straight running there.
  virtual std::optional<double> DesignTrim(const Vessel& vessel) const {
    static_cast<void>(vessel);
    return std::nullopt;
  }

  /// Called once when Dynamics binds the vessel: declares controls, published values and
  /// acceleration terms, looks up earlier modules, and returns the module's workspace.
  /// Throws InputError for a vessel it cannot work in (a rudder naming a missing propeller).
  virtual std::unique_ptr<ForceWorkspace> Bind(BindContext& context) const = 0;
  /// Called when the propulsion set point changes (Dynamics::SetPropulsion).
  virtual void SetOperatingPoint(const OperatingPoint& point, ForceWorkspace* workspace) const {
    static_cast<void>(point);
    static_cast<void>(workspace);
  }
  /// Whether the module's force is exactly zero (+-0) at every finite state while the workspace's
  /// operating point holds: all its coefficients are zero (restoring springs without
  /// stiffness, damping without a spring to scale it by). Dynamics then leaves it out of the
  /// right-hand side; adding +-0 would change no sum. (At a state with a NaN or infinite
  /// component the module's zero coefficients would have given NaN, 0 * inf; the integrator
  /// stops at such a state before evaluating it.) Asked after SetOperatingPoint. Only a
  /// module without acceleration terms, that writes no published value as it evaluates, may
  /// answer true.
  virtual bool Vanishes(const ForceWorkspace* workspace) const {
    static_cast<void>(workspace);
    return false;
  }
  /// The module's generalized force at the COR in body axes [N, N m], acceleration terms
  /// excluded, into *force; its acceleration-proportional terms into *added_mass (zeroed
  /// beforehand; nullptr unless DeclareAddedMass was called). Allocates nothing.
  virtual void Evaluate(const ForceContext& context, ForceWorkspace* workspace, Vector6* force,
                        Matrix6* added_mass) const = 0;

  /// Visits every parameter once, in file order (see ParameterVisitor). A visitor that only
  /// reads (the writer) may be given a const module through VisitParameters(...) const.
  virtual void VisitParameters(ParameterVisitor& visitor) = 0;
  void VisitParameters(ParameterVisitor& visitor) const { const_cast<ForceModule*>(this)->VisitParameters(visitor); }
  /// A problem with the values that no single key's rule catches, or nullopt.
  virtual std::optional<ModuleProblem> Check(const Vessel& vessel) const {
    static_cast<void>(vessel);
    return std::nullopt;
  }

  virtual std::unique_ptr<ForceModule> Clone() const = 0;
  virtual bool Equals(const ForceModule& other) const = 0;

 protected:
  ForceModule() = default;
  ForceModule(const ForceModule&) = default;
  ForceModule& operator=(const ForceModule&) = default;

 private:
  std::string name_;
};

/// model(), Clone and Equals for a module type with its model's name in `kModel` and a
/// defaulted operator== over its parameters.
template <class Derived>
class ForceModuleBase : public ForceModule {
 public:
  std::string_view model() const override { return Derived::kModel; }
  std::unique_ptr<ForceModule> Clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
  bool Equals(const ForceModule& other) const override {
    const auto* same = dynamic_cast<const Derived*>(&other);
    return same != nullptr && *same == static_cast<const Derived&>(*this);
  }
  /// The part of a module's defaulted operator== that its base contributes: the name.
  bool operator==(const ForceModuleBase& other) const { return name() == other.name(); }
};

/// The ordered list of a vessel's modules, with value semantics (copies clone the modules).
class ForceModuleList {
 public:
  ForceModuleList() = default;
  ForceModuleList(const ForceModuleList& other);
  ForceModuleList& operator=(const ForceModuleList& other);
  ForceModuleList(ForceModuleList&&) noexcept = default;
  ForceModuleList& operator=(ForceModuleList&&) noexcept = default;
  bool operator==(const ForceModuleList& other) const;

  std::size_t size() const { return modules_.size(); }
  bool empty() const { return modules_.empty(); }
  const ForceModule& operator[](std::size_t i) const { return *modules_[i]; }
  ForceModule& operator[](std::size_t i) { return *modules_[i]; }

  /// Appends a module; returns it. A module without a name gets its model's default name
  /// (Module::kDefaultName).
  ForceModule& Add(std::unique_ptr<ForceModule> module);
  template <class Module>
    requires std::derived_from<Module, ForceModule>
  Module& Add(Module module) {
    if (module.name().empty()) module.set_name(Module::kDefaultName);
    return static_cast<Module&>(Add(std::make_unique<Module>(std::move(module))));
  }
  /// Inserts at `index` (0: first).
  ForceModule& Insert(std::size_t index, std::unique_ptr<ForceModule> module);
  /// Removes the module named `name`; returns whether there was one.
  bool Remove(std::string_view name);
  /// Removes every module of type Module.
  template <class Module>
  void RemoveAll() {
    std::erase_if(modules_, [](const auto& m) { return dynamic_cast<const Module*>(m.get()) != nullptr; });
  }

  /// The module named `name`, or nullptr; its index, or -1.
  const ForceModule* Find(std::string_view name) const;
  ForceModule* Find(std::string_view name);
  int IndexOf(std::string_view name) const;
  /// The module named `name` if it is a Module, else nullptr.
  template <class Module>
  const Module* Find(std::string_view name) const {
    return dynamic_cast<const Module*>(Find(name));
  }
  template <class Module>
  Module* Find(std::string_view name) {
    return dynamic_cast<Module*>(Find(name));
  }
  /// Every module of type Module, in order.
  template <class Module>
  std::vector<const Module*> All() const {
    std::vector<const Module*> out;
    for (const auto& m : modules_) {
      if (const auto* typed = dynamic_cast<const Module*>(m.get())) out.push_back(typed);
    }
    return out;
  }
  template <class Module>
  std::vector<Module*> All() {
    std::vector<Module*> out;
    for (const auto& m : modules_) {
      if (auto* typed = dynamic_cast<Module*>(m.get())) out.push_back(typed);
    }
    return out;
  }
  /// The names, in order.
  std::vector<std::string> Names() const;

 private:
  std::vector<std::unique_ptr<ForceModule>> modules_;
};

/// Whether `name` can name a module: not empty, without '.', ',', '=' or a control character
/// and no space at either end (so that it can stand in a column name, X_<name>_N, a parameter
/// name, <name>.<key>, and a sweep flag, NAME=v1,v2).
bool IsModuleName(std::string_view name);

// ---------------------------------------------------------------------------------------
// The registry: models by name, as the vessel file names them.

using ForceModuleFactory = std::function<std::unique_ptr<ForceModule>()>;

/// Registers `factory` under `model` (a name in the vessel file), with the default instance
/// name of its modules. Throws std::logic_error if the model is already registered.
void RegisterForceModel(const std::string& model, const std::string& default_name, ForceModuleFactory factory);

/// Registers Module under Module::kModel with the default name Module::kDefaultName.
template <class Module>
void RegisterForceModel() {
  RegisterForceModel(Module::kModel, Module::kDefaultName, [] { return std::make_unique<Module>(); });
}

/// Registers Module at static initialisation: `const ForceModelRegistration<M> kRegistered;`
/// at namespace scope of the module's source file (a program or test that compiles that file
/// gets the model; the library's own models are registered in force_registry.cpp).
template <class Module>
struct ForceModelRegistration {
  ForceModelRegistration() { RegisterForceModel<Module>(); }
};

/// A new module of `model` named by its default name; nullptr for an unknown model.
std::unique_ptr<ForceModule> CreateForceModule(const std::string& model);
/// The registered models' names, sorted.
std::vector<std::string> RegisteredForceModels();

}  // namespace libsim
