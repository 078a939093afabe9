// Rock: the continuum counterpart of the lattice's tri-linear hydro-compressive law with
// damage-plastic coupling (seed Eq. 10-19) and its rate-dependent form (Eq. 20-22).
//
//  lattice (one normal spring, deformation u < 0)       continuum (one point, strain eps)
//  ---------------------------------------------------  -------------------------------------------
//  compression u (m)                                    kappa = -tr(eps) (volumetric compression)
//  u_c1, u_c2 (m)                                       eps_c1 = u_c1 / d, eps_c2 = u_c2 / d, with
//  d
//                                                       the lattice particle size the card's values
//                                                       refer to (lattice.particle_size); without
//                                                       raw u_c1: eps_c1 = strength.compressive / E
//  tri-linear F(u) = S(u) k_n u (Eq. 10-12)             F(kappa) of the same shape, S = F / kappa
//  damage  F = (1 - D*) k_n u, D* = max(1 - S) (15)     sigma_D = (1 - D*) C : eps
//  plastic F = (u - u_p*) k_n, u_p* recorded (18)       sigma_P = C : (eps - eps_p*), eps_p* =
//                                                       (1 - S) eps recorded at the largest
//                                                       plastic compression (1 - S) kappa
//  F = (1-l) plastic + l damage, l = lambda_dp (19)     sigma = (1-l) sigma_P + l sigma_D
//  v_bar = (u - 0.99 u_c1) / (t - t_0.99) (20)          rate = (kappa - 0.99 eps_c1) / (t - t_0.99)
//  u_c^dyn = u_c (alpha v_bar / v_ref) if > u_c (21-22) eps_c^dyn = eps_c max(1, alpha rate /
//                                                       rate_ref), rate_ref = v_ref / d
//  beta_c1, beta_c2, lambda_dp, alpha                   the same numbers
//
// In uniaxial strain (the plate-impact state) kappa = -eps_zz and sigma_zz = -S(kappa) M eps_zz for
// both the damage and the plastic form, so the longitudinal stress follows exactly the tri-linear
// curve of one lattice spring aligned with the impact, scaled from k_n to the P-wave modulus M.
// Tension does not damage (the lattice's tensile law is a separate, brittle one); damage does not
// heal, and a damaged point is softer in tension too, as the damaged spring is.
#pragma once

#include "continuum/law_common.hpp"
#include "workbench/error.hpp"
#include "workbench/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sb::continuum {

/// The tri-linear hydro-compressive curve, normalised by the stiffness: F(kappa)/K (a strain).
struct TriLinearCurve {
  double eps_c1 = 0, eps_c2 = std::numeric_limits<double>::infinity();
  double beta_c1 = 0, beta_c2 = 0;
  double force(double kappa) const {
    if (kappa <= eps_c1) return kappa;
    if (kappa <= eps_c2) return eps_c1 + beta_c1 * (kappa - eps_c1);
    return eps_c1 + beta_c1 * (eps_c2 - eps_c1) + beta_c2 * (kappa - eps_c2);
  }
  /// State parameter S = F / (K kappa) (Eq. 12); 1 in the elastic range and in tension.
  double state(double kappa) const { return kappa <= eps_c1 ? 1.0 : force(kappa) / kappa; }
};

template <bool rate_dependent> struct RockLawT : IsotropicElastic {
  static constexpr const char* name = rate_dependent ? "rock_rate" : "rock";
  struct State {
    double damage = 0;          // D*, the largest damage so far
    double plastic_measure = 0; // largest (1 - S) kappa so far
    Sym2 plastic_strain;        // eps_p*, recorded with it
    double rate_start = -1;     // time kappa first passed 0.99 eps_c1 (-1: not yet)
    double dissipated = 0;      // J/m^3, cumulative
  };
  static constexpr bool has_state = true;

  TriLinearCurve curve;
  double lambda_dp = 1;
  double alpha = 0, rate_ref = 0; // rate_ref = v_ref / d, 1/s

  static RockLawT from_body(const sb::Body& body, const LawContext& ctx) {
    const auto& m = body.material;
    const auto& raw = m.lattice;
    const std::string where = std::string("body '") + body.name + "' (material '" + m.name +
                              "'): continuum law '" + name + "' ";
    const double E = body.elastic.E, d = ctx.lattice_reference_length;
    RockLawT law;
    static_cast<IsotropicElastic&>(law) = IsotropicElastic::from(body, name);
    if (raw.uc1)
      law.curve.eps_c1 = *raw.uc1 / d;
    else if (m.strength.compressive)
      law.curve.eps_c1 = *m.strength.compressive / E;
    else
      throw sb::InputError(where + "needs lattice.uc1 or strength.compressive");
    if (!raw.beta_c1) throw sb::InputError(where + "needs lattice.beta_c1");
    if (!raw.lambda_dp) throw sb::InputError(where + "needs lattice.lambda_dp");
    law.curve.beta_c1 = *raw.beta_c1;
    law.lambda_dp = *raw.lambda_dp;
    if (raw.uc2) {
      if (!raw.beta_c2) throw sb::InputError(where + "has lattice.uc2 but no lattice.beta_c2");
      law.curve.eps_c2 = *raw.uc2 / d;
      law.curve.beta_c2 = *raw.beta_c2;
    }
    if (!(law.curve.eps_c1 > 0) || !(law.curve.eps_c2 >= law.curve.eps_c1))
      throw sb::InputError(where + "needs 0 < eps_c1 <= eps_c2 (lattice.uc1 <= lattice.uc2)");
    if (rate_dependent) {
      if (!raw.v_ref || !raw.alpha || !(*raw.v_ref > 0))
        throw sb::InputError(where + "needs lattice.v_ref > 0 and lattice.alpha");
      law.alpha = *raw.alpha;
      law.rate_ref = *raw.v_ref / d;
    }
    return law;
  }

  /// The curve at the current (possibly rate-raised) thresholds; updates the rate clock.
  TriLinearCurve current_curve(double kappa, State& st, double time) const {
    if (!rate_dependent) return curve;
    TriLinearCurve c = curve;
    if (st.rate_start < 0) {
      if (kappa > 0.99 * curve.eps_c1) st.rate_start = time;
      return c;
    }
    if (time > st.rate_start) {
      const double rate = (kappa - 0.99 * curve.eps_c1) / (time - st.rate_start);
      const double factor = std::max(1.0, alpha * rate / rate_ref);
      c.eps_c1 *= factor;
      c.eps_c2 *= factor;
    }
    return c;
  }

  Sym2 stress(const Tensor2& grad_u, const State& old, State& st, const PointStep& step) const {
    const Sym2 eps = small_strain(grad_u);
    const double kappa = -dealii::trace(eps);
    st = old;
    const TriLinearCurve c = current_curve(kappa, st, step.time);
    const double S = c.state(kappa);
    const Sym2 elastic = hooke(lame, eps); // C : eps
    if (1.0 - S > st.damage) {
      st.dissipated += lambda_dp * (1.0 - S - st.damage) * 0.5 * (elastic * eps);
      st.damage = 1.0 - S;
    }
    if (lambda_dp == 1.0) return (1.0 - st.damage) * elastic; // pure damage (rock in the seed)
    if ((1.0 - S) * kappa > st.plastic_measure) {
      const Sym2 new_plastic = (1.0 - S) * eps;
      st.dissipated +=
          (1.0 - lambda_dp) * (hooke(lame, eps - new_plastic) * (new_plastic - st.plastic_strain));
      st.plastic_measure = (1.0 - S) * kappa;
      st.plastic_strain = new_plastic;
    }
    return (1.0 - lambda_dp) * (elastic - hooke(lame, st.plastic_strain)) +
           lambda_dp * (1.0 - st.damage) * elastic;
  }

  LawEnergy energy(const Tensor2& grad_u, const State& st) const {
    const Sym2 eps = small_strain(grad_u), ee = eps - st.plastic_strain;
    const double stored = (1.0 - lambda_dp) * elastic_energy(lame, ee) +
                          lambda_dp * (1.0 - st.damage) * elastic_energy(lame, eps);
    return {stored, st.dissipated};
  }
  double damage(const State& st) const { return st.damage; }
};

using RockLaw = RockLawT<false>;
using RockRateLaw = RockLawT<true>;

} // namespace sb::continuum
