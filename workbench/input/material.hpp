// Material cards (cases/materials/*.toml): macroscopic properties shared by both methods.
// Each method maps a card to its own parameters (lattice: k_n, k_s, u*; continuum: E, nu, EOS).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace sb {

struct ElasticSet {
  double E = 0;  // Young's modulus, Pa
  double nu = 0; // Poisson's ratio
};

/// Linear Us-up shock Hugoniot with Grüneisen parameter: Us = C0 + s up.
struct ShockEos {
  double C0 = 0;     // m/s
  double s = 0;      // -
  double gamma0 = 0; // -
};

/// Macroscopic strengths (stresses, Pa), each optional; a strength maps to u* = sigma d / E.
struct Strengths {
  std::optional<double> tensile;
  std::optional<double> shear;
  std::optional<double> compressive;
  std::optional<double> yield; // J2 flow stress for the continuum's plasticity
};

struct MaterialCard {
  std::string name;
  std::string source; // where the values come from (the card's `source`)
  std::filesystem::path file;
  double density = 0;                        // kg/m^3
  std::map<std::string, ElasticSet> elastic; // "quasi_static", "dynamic", ...
  std::string default_elastic_set;           // the set a scene gets when it names none
  Strengths strength;
  std::optional<ShockEos> eos;
  /// The numbers the laws declared as card keys (dlsm_card_keys.hpp, a law's declare_card_keys)
  /// that the card gives, by full key ("lattice.uc1"), SI; a case's bodies.X.lattice.* override.
  std::map<std::string, double> law_constants;

  const ElasticSet& elastic_set(const std::string& set) const; // throws InputError
  /// The card's value of a law key, or nullopt when it gives none.
  std::optional<double> law_constant(const std::string& key) const;
};

/// Reads and validates one card. Errors name the file, key, value and expectation.
MaterialCard read_material_card(const std::filesystem::path& file);

class Schema;
class ParameterTable;
/// The keys the registered laws read from a card (law_catalog.hpp), numbers all: a card holds
/// them as they are ("lattice.uc1"), a case overrides them per body ("bodies.X.lattice.uc1").
const Schema& law_key_schema();
/// Every key a card may hold: its own (density, elastic sets, strengths, EOS) and the laws' keys.
const Schema& card_schema();

/// Sets every law constant that `t` holds as prefix + key ("" in a card, "bodies.<name>." in a
/// case, which overrides the card).
void overlay_law_constants(const ParameterTable& t, const std::string& prefix, MaterialCard& card);

/// Longitudinal (uniaxial-strain) wave speed c_L = sqrt(E(1-nu)/((1+nu)(1-2nu) rho)).
double longitudinal_wave_speed(const ElasticSet& e, double density);

/// Constrained (P-wave) modulus M = E(1-nu)/((1+nu)(1-2nu)).
double constrained_modulus(const ElasticSet& e);

} // namespace sb
