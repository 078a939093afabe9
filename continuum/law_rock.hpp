// Rock: the continuum counterpart of the lattice's tri-linear hydro-compressive springs with
// damage-plastic coupling (seed Eq. 10-19) and their rate-dependent form (Eq. 20-22), carried by
// the spring bundle of spring_bundle.hpp: every direction n of the rule is one of the lattice's
// normal springs under the normal strain eps_n = n . eps . n, with the lattice law written in
// strain (deformations divided by the length l the card's raw values refer to):
//
//  lattice spring (deformation delta, compression c)   continuum direction (strain eps_n, c =
//  -eps_n)
//  -------------------------------------------------   ------------------------------------------
//  u_c1, u_c2, u_n* (m)                               eps_c1 = u_c1 / l, eps_c2 = u_c2 / l,
//                                                      eps_t = u_n* / l (without raw u_c1:
//                                                      strength.compressive / E, as u* = sigma l /
//                                                      E)
//  envelope F(c), D* = max(1 - F / (k c)),             the same in strain units, per direction
//  u_p* = max(c - F / k) (Eq. 10-18)
//  f = (1 - l) k (delta + u_p*) + l (1 - D*) k delta   f = (1 - l)(eps_n + P*) + l (1 - D*) eps_n
//  v = (c - 0.99 u_c1) / (t - t_0.99) (Eq. 20)         rate = (c - 0.99 eps_c1) / (t - t_0.99)
//  u_c,dyn = u_c alpha v / v_ref if > 1 (Eq. 21-22)    eps_c,dyn likewise, rate_ref = v_ref / l
//  broken in tension (u_n*) or shear (u_s*):           f = min(f, 0) and no shear spring once
//  compression-only contact, no shear                  eps_n >= eps_t or |eps n - eps_n n| >= eps_s
//  negative shear springs off once a bond near them    the shear term off (B < 0) once any
//  has yielded                                         direction of the point has yielded
//
// l is the lattice's mean bond length at the scene's particle size (LawContext), so the same card
// yields at the same strain in both methods; `shockbench material` measures how far the two
// curves are apart (a lattice has a spread of bond lengths and orientations, the bundle none).
// With lattice.hugoniot_stress the card's Hugoniot adds a pressure: dP(eta) = max(0, sigma_H -
// sigma_b) at the volumetric compression eta = -tr(eps), sigma_b the springs' own uniaxial curve
// (workbench/physics/hugoniot_stiffening.hpp, the calibration the lattice's springs get from the
// same key, on the orientation average), so the point carries max(sigma_b, sigma_H) in uniaxial
// strain up to the 21 directions' quadrature of the springs' own curve (-1.4 % ... +0.3 % for
// marble from 6.5 to 15 %): the card's EOS (its Us-up Hugoniot) as the pressure beyond what the
// springs carry, with the bundle's deviator (its strength) on top. Barotropic, like the lattice's
// stiffening (elastic, no heating): its energy int dP d eta is stored; the stable step sees its
// tangent (tangent_ratio()). Where the two differ: off the uniaxial path (hydrostatic compression
// reaches dP at a third of the strain the lattice's springs need). Dissipation is counted at each
// update from the closed forms at fixed strain: a damage step dD releases 1/2 l dD eps_n^2, a
// plastic step the drop of 1/2 (1 - l)(eps_n + P*)^2, a break the energy the direction held beyond
// its contact, times A w_k.
#pragma once

#include "continuum/law_common.hpp"
#include "continuum/spring_bundle.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/dlsm_card_keys.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/physics/hydro_compressive.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

namespace sb::continuum {

/// The tri-linear hydro-compressive curve in strain units: F(c) / k at compression c (Eq. 10).
struct TriLinearCurve {
  double eps_c1 = 0, eps_c2 = std::numeric_limits<double>::infinity();
  double beta_c1 = 0, beta_c2 = 0;
  double force(double c) const { return tri_linear_envelope(c, eps_c1, eps_c2, beta_c1, beta_c2); }
};

template <bool rate_dependent> struct RockLawT : IsotropicElastic {
  static constexpr const char* name = rate_dependent ? "rock_rate" : "rock";
  static constexpr const char* counterpart = rate_dependent ? "hydro_rate" : "hydro";
  static void declare_card_keys(sb::Schema& card) {
    sb::declare_break_keys(card);
    sb::declare_hydro_keys(card);
    if (rate_dependent) sb::declare_rate_keys(card);
  }
  struct NoClock {};
  using Clock = std::conditional_t<rate_dependent, std::array<double, kBundleDirections>, NoClock>;
  static Clock unloaded_clock() {
    Clock c{};
    if constexpr (rate_dependent) c.fill(-1.0);
    return c;
  }
  struct State {
    std::array<float, kBundleDirections> damage{};  // D* per direction
    std::array<float, kBundleDirections> plastic{}; // P* per direction (compression, strain)
    Clock rate_start = unloaded_clock();            // t_0.99 per direction (-1: not loaded)
    std::uint32_t broken = 0;                       // bit k: direction k broke in tension
    unsigned char yielded = 0;                      // any direction has yielded
    double dissipated = 0;                          // J/m^3, cumulative
  };
  static constexpr bool has_state = true;

  SpringBundle bundle;
  TriLinearCurve curve;
  double lambda_dp = 1;
  double eps_t = std::numeric_limits<double>::infinity();
  double eps_s = std::numeric_limits<double>::infinity();
  double alpha = 0, rate_ref = 0;                           // rate_ref = v_ref / l, 1/s
  std::shared_ptr<const sb::HugoniotStiffening> stiffening; // lattice.hugoniot_stress, or none

  static RockLawT from_body(const sb::Body& body, const LawContext& ctx) {
    const auto& m = body.material;
    const auto raw = [&](const char* key) { return m.law_constant(std::string("lattice.") + key); };
    const std::string where = std::string("body '") + body.name + "' (material '" + m.name +
                              "'): continuum law '" + name + "' ";
    const double l = ctx.lattice_reference_length;
    RockLawT law;
    static_cast<IsotropicElastic&>(law) = IsotropicElastic::from(body, name);
    law.bundle = SpringBundle::from(law.lame);
    const sb::TriLinearStrains tri = sb::hydro_strains(body, l, where);
    law.curve = {tri.c1, tri.c2, tri.b1, tri.b2};
    // lambda_dp's range [0, 1] is the card and case schemas' (material.cpp, case_schema.cpp).
    law.lambda_dp = raw("lambda_dp").value_or(1.0);
    const BreakStrains breaks = break_strains(body, l);
    law.eps_t = breaks.tensile;
    law.eps_s = breaks.shear;
    if (rate_dependent) {
      const auto v_ref = raw("v_ref"), alpha = raw("alpha");
      if (!v_ref || !alpha || !(*v_ref > 0) || !(*alpha > 0))
        throw sb::InputError(where + "needs lattice.v_ref > 0 and lattice.alpha > 0");
      law.alpha = *alpha;
      law.rate_ref = *v_ref / l;
    }
    if (const auto top = raw("hugoniot_stress"))
      law.stiffening = sb::hugoniot_stiffening(body, *top, tri, where.substr(0, where.size() - 1));
    return law;
  }

  /// The stable step's factor: the largest tangent with the Hugoniot's pressure over the elastic.
  double tangent_ratio() const { return stiffening ? stiffening->pressure_tangent_ratio() : 1.0; }

  Sym2 stress(const Tensor2& grad_u, const State& old, State& st, const PointStep& step) const {
    Sym2 s = bundle_stress(grad_u, old, st, step);
    if (stiffening)
      s -= stiffening->pressure(-dealii::trace(small_strain(grad_u))) *
           dealii::unit_symmetric_tensor<3>();
    return s;
  }

  LawEnergy energy(const Tensor2& grad_u, const State& st) const {
    LawEnergy e = bundle_energy(grad_u, st);
    if (stiffening) e.stored += stiffening->pressure_energy(-dealii::trace(small_strain(grad_u)));
    return e;
  }

  /// Eq. 21-22 factor of direction k at compression c; runs its clock.
  double rate_factor(int k, double c, State& st, double time) const {
    if constexpr (!rate_dependent) {
      return 1.0;
    } else {
      const double threshold = 0.99 * curve.eps_c1;
      if (c < threshold) {
        st.rate_start[k] = -1.0;
        return 1.0;
      }
      if (st.rate_start[k] < 0) {
        st.rate_start[k] = time;
        return 1.0;
      }
      const double elapsed = time - st.rate_start[k];
      return elapsed > 0 ? sb::rate_factor((c - threshold) / elapsed, rate_ref, alpha) : 1.0;
    }
  }

  double direction_energy(double e, double D, double P) const {
    return 0.5 * lambda_dp * (1.0 - D) * e * e + 0.5 * (1.0 - lambda_dp) * (e + P) * (e + P);
  }

  /// The springs' stress (seed Eq. 10-22 over the bundle's directions).
  Sym2 bundle_stress(const Tensor2& grad_u, const State& old, State& st,
                     const PointStep& step) const {
    const Sym2 eps = small_strain(grad_u);
    // The time loop updates a point in place (&old == &st), so what the update needs of the old
    // state is read before st changes.
    const std::uint32_t broken_before = old.broken;
    st = old;
    // No direction's |n . eps . n| or |eps n - eps_n n| exceeds |eps| (Frobenius): an intact point
    // strained less than every threshold is Hooke's law exactly, without the 21 projections.
    const double norm = eps.norm();
    const bool intact = !st.yielded && st.broken == 0;
    if (intact && norm < 0.99 * curve.eps_c1 && norm < eps_t && norm < eps_s) {
      st.rate_start = unloaded_clock();
      return hooke(lame, eps);
    }
    std::array<double, kBundleDirections> e, f;
    SpringBundle::normal_strains(eps, e);
    // Every direction elastic and below its thresholds: the bundle is Hooke's law exactly.
    if (intact) {
      bool elastic = !(norm >= eps_s); // no shear break possible (see below)
      for (int k = 0; k < kBundleDirections && elastic; ++k)
        elastic = -e[k] < 0.99 * curve.eps_c1 && e[k] < eps_t;
      if (elastic) {
        st.rate_start = unloaded_clock();
        return hooke(lame, eps);
      }
    }
    const bool shear_before = !(bundle.B < 0 && st.yielded);
    const auto& w = SpringBundle::weights();
    for (int k = 0; k < kBundleDirections; ++k) {
      const double c = -e[k], factor = rate_factor(k, c, st, step.time);
      TriLinearCurve ck = curve;
      ck.eps_c1 *= factor;
      ck.eps_c2 *= factor;
      double D = st.damage[k], P = st.plastic[k];
      if (c > ck.eps_c1) {
        const double F = ck.force(c);
        const double Dn = std::max(D, 1.0 - F / c), Pn = std::max(P, c - F);
        st.dissipated +=
            bundle.A * w[k] *
            (0.5 * lambda_dp * (Dn - D) * e[k] * e[k] +
             0.5 * (1.0 - lambda_dp) * ((e[k] + P) * (e[k] + P) - (e[k] + Pn) * (e[k] + Pn)));
        D = Dn;
        P = Pn;
        st.damage[k] = static_cast<float>(D);
        st.plastic[k] = static_cast<float>(P);
        st.yielded = 1;
      }
      f[k] = (1.0 - lambda_dp) * (e[k] + P) + lambda_dp * (1.0 - D) * e[k];
      const std::uint32_t bit = 1u << k;
      if (!(st.broken & bit) && e[k] >= eps_t) {
        st.broken |= bit;
        if (f[k] > 0) st.dissipated += bundle.A * w[k] * direction_energy(e[k], D, P);
      }
      if (st.broken & bit) f[k] = std::min(f[k], 0.0);
    }
    const bool shear = !(bundle.B < 0 && st.yielded);
    // Shear breaks: no direction's |s| exceeds |eps| (Frobenius), so below eps_s none can break and
    // while none has broken the shear springs are the closed form.
    if (st.broken == 0 && !(norm >= eps_s)) {
      if (shear_before && !shear) st.dissipated += bundle.shear_energy(eps);
      Sym2 s = bundle.normal_stress(f);
      if (shear) s += bundle.shear_stress(eps);
      return s;
    }
    std::array<std::array<double, 3>, kBundleDirections> sv;
    std::array<double, kBundleDirections> g;
    SpringBundle::shear_strains(eps, e, sv);
    for (int k = 0; k < kBundleDirections; ++k) {
      const std::uint32_t bit = 1u << k;
      const double s2 = squared_norm(sv[k]);
      if (!(st.broken & bit) && s2 >= eps_s * eps_s) {
        st.broken |= bit;
        if (f[k] > 0)
          st.dissipated += bundle.A * w[k] * direction_energy(e[k], st.damage[k], st.plastic[k]);
        f[k] = std::min(f[k], 0.0);
      }
      // A direction's shear spring goes with its break (this update's tension breaks included).
      const bool on_before = shear_before && !(broken_before & bit);
      g[k] = shear && !(st.broken & bit) ? 1.0 : 0.0;
      if (on_before && g[k] == 0.0) st.dissipated += 0.5 * bundle.B * w[k] * s2;
    }
    Sym2 s = bundle.normal_stress(f) + bundle.shear_stress(sv, g);
    return s;
  }

  LawEnergy bundle_energy(const Tensor2& grad_u, const State& st) const {
    const Sym2 eps = small_strain(grad_u);
    if (!st.yielded && st.broken == 0) return {elastic_energy(lame, eps), st.dissipated};
    std::array<double, kBundleDirections> e;
    SpringBundle::normal_strains(eps, e);
    const auto& w = SpringBundle::weights();
    double stored = 0;
    for (int k = 0; k < kBundleDirections; ++k) {
      const double f =
          (1.0 - lambda_dp) * (e[k] + st.plastic[k]) + lambda_dp * (1.0 - st.damage[k]) * e[k];
      if ((st.broken >> k & 1u) && f >= 0) continue;
      stored += bundle.A * w[k] * direction_energy(e[k], st.damage[k], st.plastic[k]);
    }
    if (!(bundle.B < 0 && st.yielded)) {
      if (st.broken == 0) {
        stored += bundle.shear_energy(eps);
      } else {
        std::array<std::array<double, 3>, kBundleDirections> sv;
        SpringBundle::shear_strains(eps, e, sv);
        for (int k = 0; k < kBundleDirections; ++k)
          if (!(st.broken >> k & 1u)) stored += 0.5 * bundle.B * w[k] * squared_norm(sv[k]);
      }
    }
    return {stored, st.dissipated};
  }

  /// Mean damage over the directions (weights w_k), 0..1.
  double damage(const State& st) const {
    const auto& w = SpringBundle::weights();
    double d = 0;
    for (int k = 0; k < kBundleDirections; ++k)
      d += w[k] * ((st.broken >> k & 1u) ? 1.0 : static_cast<double>(st.damage[k]));
    return d;
  }
};

using RockLaw = RockLawT<false>;
using RockRateLaw = RockLawT<true>;

} // namespace sb::continuum
