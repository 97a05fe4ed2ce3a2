#pragma once
// The hull file of the strip theory (YAML, units in the keys; the format is documented in
// vessels/hulls/README.md). A hull is either generated as a prismatic hull or given as stations:
//
//   name: Fridsma prismatic hull, 20 deg deadrise, model A
//   source: "..."
//   reference_point: {from_transom_m: 0.46863, above_baseline_m: 0.0686, design_draught_m: 0.0486}
//   loading:                     # optional; needed for the running attitude
//     load_coefficient: 0.608    # or mass_kg
//     lcg_from_bow_percent_length: 59   # or lcg_from_transom_m
//     vcg_above_baseline_m: 0.0686
//   water: {rho_kgpm3: 1000, kinematic_viscosity_m2ps: 1.0e-6}   # optional, these defaults
//   strip_coefficients: {k_a: 0.68, a_BF: 1.01}   # optional; default Keuning's Delft parents
//   prismatic: {length_beam_ratio: 5, chine_beam_m: 0.2286, deadrise_deg: 20, deck_height_m: 0.15}
//   # or
//   stations:
//     - {from_transom_m: 0, keel_height_m: 0, chine_half_beam_m: 0.11, deadrise_deg: 16,
//        deck_height_m: 0.2}                                   # vertical sidewalls, or
//     - {from_transom_m: 0.1, ..., above_chine: [[0.12, 0.08], [0.125, 0.2]]}   # [half_beam_m, height_m]
//
// Every error is an InputError "file:line: col N: key: expected ..., got ...".

#include <optional>
#include <string>

#include "libsim/strip/calm_water.hpp"
#include "libsim/strip/hull_sections.hpp"
#include "libsim/strip/strip_model.hpp"

namespace libsim::strip {

/// Everything a hull file holds.
struct HullDefinition {
  std::string name;
  std::string source;
  HullSections hull;
  ReferencePoint reference;
  std::optional<Loading> loading;
  double rho = 1000.0;                  ///< [kg/m^3]
  double kinematic_viscosity = 1.0e-6;  ///< [m^2/s]
  /// k_a and a_BF from the file; when absent, KeuningParentCoefficients(midship deadrise).
  std::optional<StripCoefficients> coefficients;
};

/// Parses the text of a hull file; `path` locates the errors.
HullDefinition ParseHullFile(const std::string& text, const std::string& path);
/// Reads and parses a hull file.
HullDefinition ReadHullFile(const std::string& path);

/// The model options a hull file implies: its water, its coefficients (or Keuning's parents at
/// its midship deadrise), `sections` strips, and the remaining defaults of StripOptions.
StripOptions OptionsFor(const HullDefinition& definition, int sections = 40);

}  // namespace libsim::strip
