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

/// The seed paper's raw lattice parameters (Eq. 2, 4, 10-22), each optional.
struct LatticeRawParameters {
  std::optional<double> un_star;   // ultimate normal (tensile) deformation, m
  std::optional<double> us_star;   // ultimate shear deformation, m
  std::optional<double> uc1;       // first hydro-compressive yield deformation, m (magnitude)
  std::optional<double> uc2;       // second hydro-compressive yield deformation, m (magnitude)
  std::optional<double> beta_c1;   // stiffness reduction after first yield
  std::optional<double> beta_c2;   // stiffness reduction after second yield
  std::optional<double> lambda_dp; // damage (1) - plastic (0) coupling
  std::optional<double> v_ref;     // reference deformation rate, m/s
  std::optional<double> alpha;     // rate coefficient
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
  LatticeRawParameters lattice;

  const ElasticSet& elastic_set(const std::string& set) const; // throws InputError
};

/// Reads and validates one card. Errors name the file, key, value and expectation.
MaterialCard read_material_card(const std::filesystem::path& file);

class ParameterTable;
/// Sets every raw lattice parameter that `t` holds under `prefix` ("lattice." in a card,
/// "bodies.<name>.lattice." in a case, which overrides the card).
void overlay_lattice_raw(const ParameterTable& t, const std::string& prefix,
                         LatticeRawParameters& L);

/// Longitudinal (uniaxial-strain) wave speed c_L = sqrt(E(1-nu)/((1+nu)(1-2nu) rho)).
double longitudinal_wave_speed(const ElasticSet& e, double density);

/// Constrained (P-wave) modulus M = E(1-nu)/((1+nu)(1-2nu)).
double constrained_modulus(const ElasticSet& e);

} // namespace sb
