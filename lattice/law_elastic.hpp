// Linear elastic springs: f_n = k_n delta (Eq. 2 without a strength), full shear spring.
#pragma once

#include "lattice/law_parameters.hpp"
#include "lattice/spring_response.hpp"

namespace sb::lattice {

struct ElasticLaw {
  static constexpr const char* name = "elastic";
  static constexpr bool stateful = false;
  static constexpr bool linear = true; // f_n = k_n delta at every deformation (fused kernel)
  struct State {};

  static void declare_card_keys(Schema&) {} // E and nu only
  static LawParameters from_card(const Body&, double) { return {}; }

  static SpringResponse respond(const LawParameters&, State&, const BondDeformation& d) {
    return {d.kn * d.delta, 1.0, 0.0};
  }
  static double stored_energy(const LawParameters&, const State&, const BondDeformation& d) {
    return 0.5 * d.kn * d.delta * d.delta + 0.5 * d.ks * d.shear2;
  }
  static double damage(const State&) { return 0.0; }
};

} // namespace sb::lattice
