#include "workbench/input/material.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/law_catalog.hpp"
#include "workbench/input/parameters.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace sb {

const Schema& law_key_schema() {
  static const Schema schema = [] {
    if (registered_laws().empty())
      throw std::logic_error("law_key_schema: no law is registered (the program links no method; "
                             "see sb_link_methods in CMakeLists.txt)");
    Schema s;
    for (const auto& law : registered_laws())
      law.declare_card_keys(s);
    for (const auto& d : s.declarations())
      if (d.type != ParamType::number)
        throw std::logic_error("law_key_schema: law key '" + d.key + "' is not a number");
    return s;
  }();
  return schema;
}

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
    // The keys the laws read, declared by the laws (law_catalog.hpp).
    for (const auto& law : registered_laws())
      law.declare_card_keys(s);
    return s;
  }();
  return schema;
}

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
  overlay_law_constants(t, "", c);
  return c;
}

std::optional<double> MaterialCard::law_constant(const std::string& key) const {
  const auto it = law_constants.find(key);
  if (it == law_constants.end()) return std::nullopt;
  return it->second;
}

void overlay_law_constants(const ParameterTable& t, const std::string& prefix, MaterialCard& c) {
  for (const auto& d : law_key_schema().declarations())
    if (t.has(prefix + d.key)) c.law_constants[d.key] = t.number(prefix + d.key);
}

double constrained_modulus(const ElasticSet& e) {
  return e.E * (1.0 - e.nu) / ((1.0 + e.nu) * (1.0 - 2.0 * e.nu));
}

double longitudinal_wave_speed(const ElasticSet& e, double density) {
  return std::sqrt(constrained_modulus(e) / density);
}

} // namespace sb
