#include "workbench/input/material.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/parameters.hpp"

#include <cmath>
#include <fmt/format.h>

namespace sb {
namespace {

// Every key a material card may hold, declared once.
const Schema& card_schema() {
  static const Schema schema = [] {
    Schema s;
    using T = ParamType;
    s.declare("name", T::string, dim::none, "material name");
    s.declare("description", T::string, dim::none, "free text", "\"\"");
    s.declare("source", T::string, dim::none, "where the values come from", "\"\"");
    positive(s.declare("density", T::number, dim::density, "mass density rho0"));
    s.declare("default_elastic_set", T::string, dim::none,
              "elastic set used when a scene does not choose one");
    positive(
        s.declare("elastic.*.E", T::number, dim::stress, "Young's modulus of this elastic set"));
    auto& nu = s.declare("elastic.*.nu", T::number, dim::none, "Poisson's ratio of this set");
    nu.min = -1.0;
    nu.max = 0.5;
    nu.min_exclusive = nu.max_exclusive = true;
    for (const char* k : {"tensile", "shear", "compressive", "yield"})
      s.declare(std::string("strength.") + k, T::number, dim::stress,
                std::string(k) + " strength (lattice: u* = sigma d/E)")
          .min = 0;
    s.declare("eos.C0", T::number, dim::velocity, "bulk sound speed of the Us-up Hugoniot").min = 0;
    s.declare("eos.s", T::number, dim::none, "slope of the Us-up Hugoniot").min = 0;
    s.declare("eos.gamma0", T::number, dim::none, "Grueneisen parameter").min = 0;
    for (const char* k : {"un_star", "us_star", "uc1", "uc2"})
      s.declare(std::string("lattice.") + k, T::number, dim::length,
                std::string("raw DLSM deformation ") + k + " (paper Eq. 2, 4, 10)")
          .min = 0;
    s.declare("lattice.beta_c1", T::number, dim::none,
              "stiffness factor after first yield (Eq. 10)");
    s.declare("lattice.beta_c2", T::number, dim::none,
              "stiffness factor after second yield (Eq. 10)");
    auto& l = s.declare("lattice.lambda_dp", T::number, dim::none,
                        "damage (1) - plastic (0) coupling (Eq. 19)");
    l.min = 0;
    l.max = 1;
    positive(s.declare("lattice.v_ref", T::number, dim::velocity,
                       "reference deformation rate (Eq. 21)"));
    s.declare("lattice.alpha", T::number, dim::none, "rate coefficient (Eq. 21-22)").min = 0;
    return s;
  }();
  return schema;
}

} // namespace

const ElasticSet& MaterialCard::elastic_set(const std::string& set) const {
  const auto it = elastic.find(set);
  if (it == elastic.end()) {
    std::string known;
    for (const auto& [k, v] : elastic)
      known += (known.empty() ? "" : ", ") + k;
    throw InputError(
        fmt::format("{}: no elastic set '{}' (the card has: {})", file.string(), set, known));
  }
  return it->second;
}

MaterialCard read_material_card(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw InputError(fmt::format("{}: material card not found", file.string()));
  ParameterTable t(card_schema(), file.string());
  t.load_file();
  MaterialCard c;
  c.file = file;
  c.name = t.string("name");
  c.source = t.string("source");
  c.density = t.number("density");
  for (const auto& set : t.instances("elastic")) {
    const std::string p = "elastic." + set + ".";
    c.elastic[set] = ElasticSet{t.number(p + "E"), t.number(p + "nu")};
  }
  if (c.elastic.empty())
    throw InputError(
        fmt::format("{}: missing key 'elastic.<set>.E' (at least one elastic set)", file.string()));
  c.default_elastic_set = t.string("default_elastic_set");
  try {
    c.elastic_set(c.default_elastic_set);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: key 'default_elastic_set': {}", file.string(), e.what()));
  }
  c.strength.tensile = t.optional_number("strength.tensile");
  c.strength.shear = t.optional_number("strength.shear");
  c.strength.compressive = t.optional_number("strength.compressive");
  c.strength.yield = t.optional_number("strength.yield");
  const bool any_eos = t.has("eos.C0") || t.has("eos.s") || t.has("eos.gamma0");
  if (any_eos) c.eos = ShockEos{t.number("eos.C0"), t.number("eos.s"), t.number("eos.gamma0")};
  overlay_lattice_raw(t, "lattice.", c.lattice);
  return c;
}

void overlay_lattice_raw(const ParameterTable& t, const std::string& prefix,
                         LatticeRawParameters& L) {
  const std::pair<const char*, std::optional<double>*> fields[] = {{"un_star", &L.un_star},
                                                                   {"us_star", &L.us_star},
                                                                   {"uc1", &L.uc1},
                                                                   {"uc2", &L.uc2},
                                                                   {"beta_c1", &L.beta_c1},
                                                                   {"beta_c2", &L.beta_c2},
                                                                   {"lambda_dp", &L.lambda_dp},
                                                                   {"v_ref", &L.v_ref},
                                                                   {"alpha", &L.alpha}};
  for (const auto& [key, field] : fields)
    if (t.has(prefix + key)) *field = t.number(prefix + key);
}

double constrained_modulus(const ElasticSet& e) {
  return e.E * (1.0 - e.nu) / ((1.0 + e.nu) * (1.0 - 2.0 * e.nu));
}

double longitudinal_wave_speed(const ElasticSet& e, double density) {
  return std::sqrt(constrained_modulus(e) / density);
}

} // namespace sb
