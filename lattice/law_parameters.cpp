#include "lattice/law_parameters.hpp"

#include <fmt/format.h>

namespace sb::lattice {

std::string law_needs(const Body& body, const char* law, const char* key) {
  return fmt::format("bodies.{} (card {}): lattice law '{}' needs lattice.{}", body.name,
                     body.material.file.string(), law, key);
}

LawParameters break_parameters(const Body& body, double d) {
  const MaterialCard& c = body.material;
  const auto& st = body.material.strength;
  // u* = sigma d / E: the deformation at which a spring of the lattice carries the strength.
  const auto from_strength = [&](const std::optional<double>& sigma) {
    return sigma ? *sigma * d / body.elastic.E : LawParameters::never;
  };
  LawParameters p;
  const auto un_star = c.law_constant("lattice.un_star");
  const auto us_star = c.law_constant("lattice.us_star");
  p.un_star = un_star ? *un_star : from_strength(st.tensile);
  p.us_star = us_star ? *us_star : from_strength(st.shear);
  return p;
}

double law_reference_length(const Scene& scene, double lattice_mean_bond_length) {
  return strain_thresholds(scene.lattice.thresholds) ? scene.continuum.bond_length
                                                     : lattice_mean_bond_length;
}

} // namespace sb::lattice
