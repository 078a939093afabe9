// Linear isotropic elasticity (small strain): sigma = lambda tr(eps) I + 2 mu eps, with E and nu
// from the body's chosen elastic set. Stored energy W = 1/2 sigma : eps. No history.
#pragma once

#include "continuum/law_common.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/scene.hpp"

#include <cmath>
#include <string>

namespace sb::continuum {

struct ElasticLaw : IsotropicElastic {
  static constexpr const char* name = "elastic";
  static constexpr const char* counterpart = "elastic";
  static void declare_card_keys(sb::Schema&) {} // E and nu only
  struct State {};
  static constexpr bool has_state = false;

  static ElasticLaw from_body(const sb::Body& body, const LawContext&) {
    return ElasticLaw{IsotropicElastic::from(body, name)};
  }

  Sym2 stress(const Tensor2& grad_u, const State&, State&, const PointStep&) const {
    return hooke(lame, small_strain(grad_u));
  }
  LawEnergy energy(const Tensor2& grad_u, const State&) const {
    const Sym2 eps = small_strain(grad_u);
    return {elastic_energy(lame, eps), 0.0};
  }
  double damage(const State&) const { return 0.0; }
};

} // namespace sb::continuum
