// Rate-dependent hydro-compressive spring (seed Eq. 20-22): the tri-linear law of law_hydro.hpp
// whose yield deformations grow with the time-non-local average deformation rate
//   v(t) = (c(t) - 0.99 u_c1) / (t - t_0.99)                                        (Eq. 20)
// measured from the moment t_0.99 the compression c passed 0.99 u_c1 (found by linear
// interpolation within the step), and only while it stays beyond it:
//   u_c1,dyn = u_c1 alpha v / v_ref,  u_c2,dyn = u_c2 alpha v / v_ref   if alpha v > v_ref
//   u_c1,dyn = u_c1,                  u_c2,dyn = u_c2                   else   (Eq. 21-22)
// (Eq. 22 prints v_ref^0 in the numerator; it is read as the same v_ref as in Eq. 21.)
// When the spring unloads below 0.99 u_c1 the average restarts on the next loading. With
// lattice.thresholds = "strain" u_c1, u_c2 and v_ref are the bond's (times threshold_scale), so the
// factor depends on the strain rate alone, as the continuum's rock_rate has it; "equalized" scales
// all three by the bond's normal_factor too (its deformation rate is that factor times the
// affine one).
#pragma once

#include "lattice/law_hydro.hpp"

namespace sb::lattice {

using sb::rate_factor; // Eq. 21-22, workbench/physics/hydro_compressive.hpp

/// The hydro spring's history and Eq. 20's start: the time the spring passed 0.99 u_c1 (while
/// rate_active). Plain hydro bonds do not carry it: 40 bytes each instead of 48.
struct HydroRateHistory : HydroHistory {
  double rate_start = 0;
};
static_assert(sizeof(HydroHistory) == 40 && sizeof(HydroRateHistory) == 48,
              "the bond histories are meant to pack: hydro 40 bytes, hydro_rate 48");

struct HydroRateLaw {
  static constexpr const char* name = "hydro_rate";
  static constexpr bool stateful = true;
  static constexpr bool guards_negative_shear = true;
  using State = HydroRateHistory;
  static bool yielded(const State& st) { return hydro_yielded(st); }

  static void declare_card_keys(Schema& card) {
    HydroLaw::declare_card_keys(card);
    declare_rate_keys(card);
  }
  /// Hydro's parameters, then Eq. 21-22's v_ref and alpha (raw, both > 0). Throws InputError.
  static LawParameters from_card(const Body& body, double d) {
    LawParameters p = HydroLaw::from_card(body, d, name);
    const auto v_ref = body.material.law_constant("lattice.v_ref");
    const auto alpha = body.material.law_constant("lattice.alpha");
    if (!v_ref) throw InputError(law_needs(body, name, "v_ref"));
    if (!alpha) throw InputError(law_needs(body, name, "alpha"));
    p.v_ref = *v_ref;
    p.rate_alpha = *alpha;
    if (!(p.v_ref > 0) || !(p.rate_alpha > 0))
      throw InputError(fmt::format("bodies.{}: hydro_rate needs v_ref > 0 and alpha > 0 (got {} "
                                   "m/s, {})",
                                   body.name, p.v_ref, p.rate_alpha));
    return p;
  }
  static double tangent_ratio(const LawParameters& p) { return HydroLaw::tangent_ratio(p); }

  [[gnu::always_inline]] static SpringResponse respond(const LawParameters& p, State& st,
                                                       const BondDeformation& d) {
    const double scale = threshold_scale(p, d.length), normal = normal_threshold_scale(scale, d);
    const double uc1 = p.uc1 * normal, uc2 = p.uc2 * normal, v_ref = p.v_ref * normal;
    const double c = -d.delta, c_prev = -st.delta_prev, threshold = 0.99 * uc1;
    double factor = 1.0;
    if (c >= threshold) {
      if (!st.rate_active) {
        // Passed 0.99 u_c1 since the previous update (at time - dt, compression c_prev): the
        // crossing time by linear interpolation within the step.
        const double frac = c > c_prev ? (c - threshold) / (c - c_prev) : 0.0;
        st.rate_start = d.time - std::min(frac, 1.0) * d.dt;
        st.rate_active = 1;
      }
      const double elapsed = d.time - st.rate_start;
      if (elapsed > 0) factor = rate_factor((c - threshold) / elapsed, v_ref, p.rate_alpha);
    } else {
      st.rate_active = 0;
    }
    return hydro_update(p, uc1 * factor, uc2 * factor, scale, st, d);
  }
  static double stored_energy(const LawParameters& p, const State& st, const BondDeformation& d) {
    return hydro_stored_energy(p, st, d);
  }
  static double damage(const State& st) { return st.broken ? 1.0 : st.damage; }
};

} // namespace sb::lattice
