// Linear isotropic elasticity (small strain): sigma = lambda tr(eps) I + 2 mu eps, with E and nu
// from the body's chosen elastic set. Stored energy W = 1/2 sigma : eps. No history.
#pragma once

#include "continuum/law_common.hpp"
#include "workbench/error.hpp"
#include "workbench/scene.hpp"

#include <cmath>
#include <string>

namespace sb::continuum {

struct ElasticLaw {
  static constexpr const char* name = "elastic";
  struct State {};
  static constexpr bool has_state = false;

  Lame lame;
  double rho0 = 0;

  static ElasticLaw from_body(const sb::Body& body, const LawContext&) {
    const double E = body.elastic.E, nu = body.elastic.nu, rho = body.material.density;
    if (!(E > 0) || !(nu > -1 && nu < 0.5) || !(rho > 0))
      throw sb::InputError("body '" + body.name + "': continuum law 'elastic' needs E > 0, " +
                           "-1 < nu < 0.5 and density > 0 (elastic set '" + body.elastic_set +
                           "' of material '" + body.material.name + "')");
    return ElasticLaw{Lame::from(E, nu), rho};
  }

  double density() const { return rho0; }
  double wave_speed() const { return std::sqrt(lame.constrained() / rho0); }

  Sym2 stress(const Tensor2& grad_u, const State&, State&, const PointStep&) const {
    return hooke(lame, small_strain(grad_u));
  }
  LawEnergy energy(const Tensor2& grad_u, const State&) const {
    const Sym2 eps = small_strain(grad_u);
    return {0.5 * (hooke(lame, eps) * eps), 0.0};
  }
  double damage(const State&) const { return 0.0; }
};

} // namespace sb::continuum
