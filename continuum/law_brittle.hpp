// Brittle: the continuum counterpart of the lattice's brittle springs (seed Eq. 2 and 4), carried
// by the spring bundle of spring_bundle.hpp. Each direction n of the rule is one lattice spring:
// its normal strain eps_n = n . eps . n and its shear strain s = eps n - eps_n n. It breaks for
// good when eps_n >= eps_t = u_n* / l (tension) or |s| >= eps_s = u_s* / l (shear), l the
// lattice's mean bond length (law_common.hpp), or, without raw lattice values, eps_t =
// strength.tensile / E and eps_s = strength.shear / E (the lattice maps strengths the same way,
// u* = sigma l / E). A broken direction is a zero-strength contact, as a broken bond: its normal
// spring pushes back in compression only and its shear spring is gone; the elastic energy it held
// beyond that is dissipated at the break. Intact, the bundle is Hooke's law exactly.
#pragma once

#include "continuum/law_common.hpp"
#include "continuum/spring_bundle.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sb::continuum {

struct BrittleLaw : IsotropicElastic {
  static constexpr const char* name = "brittle";
  static constexpr const char* counterpart = "brittle";
  static void declare_card_keys(sb::Schema& card) { sb::declare_break_keys(card); }
  struct State {
    std::uint32_t broken = 0; // bit k: direction k broke
    double dissipated = 0;    // J/m^3
  };
  static constexpr bool has_state = true;

  SpringBundle bundle;
  double eps_t = std::numeric_limits<double>::infinity();
  double eps_s = std::numeric_limits<double>::infinity();

  static BrittleLaw from_body(const sb::Body& body, const LawContext& ctx) {
    BrittleLaw law;
    static_cast<IsotropicElastic&>(law) = IsotropicElastic::from(body, name);
    law.bundle = SpringBundle::from(law.lame);
    const auto& m = body.material;
    const BreakStrains b = break_strains(body, ctx.lattice_reference_length);
    law.eps_t = b.tensile;
    law.eps_s = b.shear;
    if (!(law.eps_t > 0) || !(law.eps_s > 0))
      throw sb::InputError("body '" + body.name + "' (material '" + m.name +
                           "'): continuum law 'brittle' needs positive lattice.un_star / "
                           "strength.tensile and lattice.us_star / strength.shear");
    return law;
  }

  Sym2 stress(const Tensor2& grad_u, const State& old, State& st, const PointStep&) const {
    const Sym2 eps = small_strain(grad_u);
    st = old;
    // No direction's strains exceed |eps| (Frobenius): below both thresholds nothing can break.
    const double norm = eps.norm();
    if (st.broken == 0 && norm < eps_t && norm < eps_s) return hooke(lame, eps);
    std::array<double, kBundleDirections> e, f, g;
    std::array<std::array<double, 3>, kBundleDirections> s;
    SpringBundle::normal_strains(eps, e);
    SpringBundle::shear_strains(eps, e, s);
    const auto& w = SpringBundle::weights();
    for (int k = 0; k < kBundleDirections; ++k) {
      const std::uint32_t bit = 1u << k;
      const double s2 = squared_norm(s[k]);
      if (!(st.broken & bit) && (e[k] >= eps_t || s2 >= eps_s * eps_s)) {
        st.broken |= bit;
        const double kept = e[k] < 0 ? 0.5 * bundle.A * e[k] * e[k] : 0.0;
        st.dissipated += w[k] * (0.5 * bundle.A * e[k] * e[k] + 0.5 * bundle.B * s2 - kept);
      }
      const bool broken = st.broken & bit;
      f[k] = broken ? std::min(e[k], 0.0) : e[k];
      g[k] = broken ? 0.0 : 1.0;
    }
    if (st.broken == 0) return hooke(lame, eps);
    return bundle.normal_stress(f) + bundle.shear_stress(s, g);
  }

  LawEnergy energy(const Tensor2& grad_u, const State& st) const {
    const Sym2 eps = small_strain(grad_u);
    if (st.broken == 0) return {elastic_energy(lame, eps), st.dissipated};
    std::array<double, kBundleDirections> e;
    std::array<std::array<double, 3>, kBundleDirections> s;
    SpringBundle::normal_strains(eps, e);
    SpringBundle::shear_strains(eps, e, s);
    const auto& w = SpringBundle::weights();
    double stored = 0;
    for (int k = 0; k < kBundleDirections; ++k) {
      if (st.broken >> k & 1u) {
        if (e[k] < 0) stored += w[k] * 0.5 * bundle.A * e[k] * e[k];
      } else {
        const double s2 = squared_norm(s[k]);
        stored += w[k] * (0.5 * bundle.A * e[k] * e[k] + 0.5 * bundle.B * s2);
      }
    }
    return {stored, st.dissipated};
  }

  /// Fraction of the directions (weights w_k) broken.
  double damage(const State& st) const {
    const auto& w = SpringBundle::weights();
    double d = 0;
    for (int k = 0; k < kBundleDirections; ++k)
      if (st.broken >> k & 1u) d += w[k];
    return d;
  }
};

} // namespace sb::continuum
