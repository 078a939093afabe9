// Tri-linear hydro-compressive normal spring with damage-plastic coupling (seed Eq. 10-19).
//
// With c = -delta the compression of the spring, the loading envelope (Eq. 10) is
//   F(c) = k c                                          c <= u_c1
//        = k u_c1 + b1 k (c - u_c1)                      u_c1 < c <= u_c2
//        = k u_c1 + b1 k (u_c2 - u_c1) + b2 k (c - u_c2)  c > u_c2       (clamped at F >= 0)
// read as damage D(c) = 1 - F/(k c) (Eq. 12-14) or as plastic deformation u_p(c) = c - F/k
// (Eq. 17). The maxima D* and u_p* over the loading history (Eq. 15, 18) give the coupled force
// (Eq. 19, with signed delta and u_p* taken as a compressive offset):
//   f_n = (1 - lambda) k (delta + u_p*) + lambda (1 - D*) k delta      (tension > 0)
// so that unloading follows the secant for lambda = 1 (Fig. 4a) and the elastic slope k from a
// shifted origin for lambda = 0 (Fig. 4b), and loading beyond the recorded maximum follows the
// envelope. On top of it the bond breaks in tension (u_n*) or shear (u_s*) like the brittle law,
// leaving a compression-only contact that keeps the spring's compressive history (a plastically
// shortened copper bond must not snap back to its original length).
// Dissipated energy per update = trapezoidal work of f_n over the step minus the change of the
// recoverable energy 1/2 lambda (1-D*) k delta^2 + 1/2 (1-lambda) k (delta + u_p*)^2.
//
// With lattice.hugoniot_stress on the card (off in the paper's cards) an elastic compressive
// force k l G(c / l) joins the spring (workbench/physics/hugoniot_stiffening.hpp; l the bond's
// length): calibrated on the card's [eos] Hugoniot so that the lattice in uniaxial strain carries
// max(its tri-linear curve, the Hugoniot), unchanged by damage or breaks (it pushes, like a
// contact), its energy stored.
//
// Negative shear springs (k_s < 0, nu > 0.25: copper, PMMA) are only admissible while the normal
// springs around them back them (together they make the stiffness positive definite). Once a
// bond has yielded, or one of its particles has a yielded bond of the same law (near_yield, from
// the previous update), its negative shear spring is switched off: without that a yielding
// copper flyer (beta = 0, zero tangent) has a negative tangent stiffness and blows up within a
// few steps. Positive shear springs are left as the seed has them (they fail only by u_s*).
#pragma once

#include "lattice/law_parameters.hpp"
#include "lattice/spring_response.hpp"
#include "workbench/base/error.hpp"
#include "workbench/physics/hydro_compressive.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {

/// Eq. 10: compressive force magnitude on the loading envelope at compression c >= 0.
[[gnu::always_inline]] inline double hydro_envelope(double c, double kn, double uc1, double uc2,
                                                    double b1, double b2) {
  return kn * tri_linear_envelope(c, uc1, uc2, b1, b2);
}

/// History of one hydro-compressive spring (40 bytes; the rate law's adds its start time,
/// law_hydro_rate.hpp).
struct HydroHistory {
  double damage = 0;     // D*, Eq. 15
  double plastic = 0;    // u_p* (compression magnitude), Eq. 18, m
  double delta_prev = 0; // delta of the previous update, m
  double fn_prev = 0;    // f_n of the previous update, N
  unsigned char broken = 0;
  unsigned char rate_active = 0; // the rate law's (Eq. 20), here in the padding the flag leaves
};

inline bool hydro_yielded(const HydroHistory& h) {
  return h.damage > 0 || h.plastic > 0;
}

/// A negative shear spring (k_s < 0) is switched off once its bond or a neighbour has yielded
/// (see the header comment).
[[gnu::always_inline]] inline bool negative_shear_off(const HydroHistory& h,
                                                      const BondDeformation& d) {
  return d.ks < 0 && (d.near_yield || hydro_yielded(h));
}

/// Eq. 19 force for given history.
[[gnu::always_inline]] inline double hydro_force(double delta, double kn, double lambda, double D,
                                                 double P) {
  return (1.0 - lambda) * kn * (delta + P) + lambda * (1.0 - D) * kn * delta;
}

[[gnu::always_inline]] inline double hydro_recoverable_energy(double delta, double kn,
                                                              double lambda, double D, double P) {
  return 0.5 * lambda * (1.0 - D) * kn * delta * delta +
         0.5 * (1.0 - lambda) * kn * (delta + P) * (delta + P);
}

/// The Hugoniot stiffening's force (N, compression < 0) and energy (J) on a bond of length l.
[[gnu::always_inline]] inline double stiffening_force(const LawParameters& p, double delta,
                                                      double kn, double l) {
  return p.stiffening && delta < 0 ? -kn * l * p.stiffening->force(-delta / l) : 0.0;
}
[[gnu::always_inline]] inline double stiffening_energy(const LawParameters& p, double delta,
                                                       double kn, double l) {
  return p.stiffening && delta < 0 ? kn * l * l * p.stiffening->energy(-delta / l) : 0.0;
}

/// Recoverable energy of a hydro bond: the spring's (Eq. 19) when intact; once broken only its
/// compressive part remains (a zero-strength contact that keeps the crushed spring's history);
/// the stiffening's in both.
[[gnu::always_inline]] inline double hydro_bond_energy(const LawParameters& p,
                                                       const HydroHistory& h, double delta,
                                                       double kn, double l) {
  const double stiff = stiffening_energy(p, delta, kn, l);
  const double rec = hydro_recoverable_energy(delta, kn, p.lambda_dp, h.damage, h.plastic);
  if (!h.broken) return rec + stiff;
  return (hydro_force(delta, kn, p.lambda_dp, h.damage, h.plastic) < 0 ? rec : 0.0) + stiff;
}

/// One update of a hydro-compressive bond with yield deformations uc1, uc2 (static or dynamic,
/// the bond's threshold_scale and normal_factor included; `scale` is the threshold_scale alone,
/// for the breaks).
/// A bond broken in tension or shear becomes a zero-strength contact that keeps its compressive
/// history: f_n = min(Eq. 19, 0), no shear (a plastically shortened copper bond must not snap
/// back to its original length as a contact).
[[gnu::always_inline]] inline SpringResponse hydro_update(const LawParameters& p, double uc1,
                                                          double uc2, double scale, HydroHistory& h,
                                                          const BondDeformation& d) {
  SpringResponse r;
  const double lam = p.lambda_dp;
  const double stored_before = hydro_bond_energy(p, h, h.delta_prev, d.kn, d.length);
  const bool shear_off_before = negative_shear_off(h, d);
  if (!h.broken && bond_breaks(p, d, scale)) {
    // Break: the shear spring's energy goes (the normal part through the work balance below).
    h.broken = 1;
    if (!shear_off_before) r.dissipated += 0.5 * d.ks * d.shear2;
  }
  const double c = -d.delta;
  if (c > uc1) {
    const double F = hydro_envelope(c, d.kn, uc1, uc2, p.beta_c1, p.beta_c2);
    h.damage = std::max(h.damage, 1.0 - F / (d.kn * c));
    h.plastic = std::max(h.plastic, c - F / d.kn);
  }
  r.fn = hydro_force(d.delta, d.kn, lam, h.damage, h.plastic);
  if (h.broken) {
    r.fn = std::min(r.fn, 0.0);
    r.shear_factor = 0.0;
  } else if (negative_shear_off(h, d)) { // with the history of this update
    r.shear_factor = 0.0;
  }
  r.fn += stiffening_force(p, d.delta, d.kn, d.length);
  // Normal spring: trapezoidal work over the update minus the change of recoverable energy.
  const double work = 0.5 * (h.fn_prev + r.fn) * (d.delta - h.delta_prev);
  r.dissipated += work - (hydro_bond_energy(p, h, d.delta, d.kn, d.length) - stored_before);
  h.delta_prev = d.delta;
  h.fn_prev = r.fn;
  return r;
}

inline double hydro_stored_energy(const LawParameters& p, const HydroHistory& h,
                                  const BondDeformation& d) {
  // A negative shear spring switched off near yielding holds no energy.
  const double shear = h.broken || negative_shear_off(h, d) ? 0.0 : 1.0;
  return hydro_bond_energy(p, h, d.delta, d.kn, d.length) + 0.5 * shear * d.ks * d.shear2;
}

struct HydroLaw {
  static constexpr const char* name = "hydro";
  static constexpr bool stateful = true;
  static constexpr bool guards_negative_shear = true;
  using State = HydroHistory;
  static bool yielded(const State& st) { return hydro_yielded(st); }

  static void declare_card_keys(Schema& card) {
    declare_break_keys(card);
    declare_hydro_keys(card);
  }
  /// The breaks (brittle's), then Eq. 10: u_c1 raw or strength.compressive d / E, u_c2, beta_c1,
  /// beta_c2 and lambda_dp (Eq. 19; its range is the card schema's) raw. Throws InputError.
  static LawParameters from_card(const Body& body, double d, const char* law = name) {
    LawParameters p = break_parameters(body, d);
    const MaterialCard& c = body.material;
    if (const auto uc1 = c.law_constant("lattice.uc1"))
      p.uc1 = *uc1;
    else if (body.material.strength.compressive)
      p.uc1 = *body.material.strength.compressive * d / body.elastic.E;
    else
      throw InputError(law_needs(body, law, "uc1") + " or strength.compressive");
    p.uc2 = c.law_constant("lattice.uc2").value_or(p.uc2);
    p.beta_c1 = c.law_constant("lattice.beta_c1").value_or(p.beta_c1);
    p.beta_c2 = c.law_constant("lattice.beta_c2").value_or(p.beta_c2);
    p.lambda_dp = c.law_constant("lattice.lambda_dp").value_or(p.lambda_dp);
    if (!(p.uc1 > 0) || !(p.uc2 > p.uc1))
      throw InputError(fmt::format("bodies.{}: hydro law needs 0 < uc1 < uc2 (got uc1 = {} m, "
                                   "uc2 = {} m)",
                                   body.name, p.uc1, p.uc2));
    if (p.beta_c1 > 1 || p.beta_c2 > 1)
      throw InputError(fmt::format("bodies.{}: beta_c1 = {}, beta_c2 = {}: the hydro law needs "
                                   "beta <= 1 (a yield cannot stiffen the spring)",
                                   body.name, p.beta_c1, p.beta_c2));
    if (const auto top = c.law_constant("lattice.hugoniot_stress"))
      p.stiffening =
          hugoniot_stiffening(body, *top, {p.uc1 / d, p.uc2 / d, p.beta_c1, p.beta_c2},
                              fmt::format("bodies.{}: lattice law '{}'", body.name, law));
    return p;
  }
  /// Stable-step contribution: the largest tangent stiffness of the spring over k_n; with the
  /// stiffening a modal estimate instead, the uniaxial tangent modulus over the elastic one at
  /// lattice.hugoniot_stress (HugoniotStiffening::tangent_ratio() says why).
  static double tangent_ratio(const LawParameters& p) {
    return std::max({1.0, std::abs(p.beta_c1), std::abs(p.beta_c2),
                     p.stiffening ? p.stiffening->tangent_ratio() : 0.0});
  }

  [[gnu::always_inline]] static SpringResponse respond(const LawParameters& p, State& st,
                                                       const BondDeformation& d) {
    const double scale = threshold_scale(p, d.length), normal = normal_threshold_scale(scale, d);
    return hydro_update(p, p.uc1 * normal, p.uc2 * normal, scale, st, d);
  }
  static double stored_energy(const LawParameters& p, const State& st, const BondDeformation& d) {
    return hydro_stored_energy(p, st, d);
  }
  static double damage(const State& st) { return st.broken ? 1.0 : st.damage; }
};

} // namespace sb::lattice
