// Brittle springs (Eq. 2 and 4): the bond breaks for good when its normal deformation reaches
// u_n* (tension) or its shear deformation |s| reaches u_s* (both times threshold_scale); a broken
// bond is a zero-strength contact (compression only, no shear). The elastic energy the bond held
// beyond what the contact keeps is counted as dissipated at the break.
#pragma once

#include "lattice/law_parameters.hpp"
#include "lattice/spring_response.hpp"

namespace sb::lattice {

struct BrittleLaw {
  static constexpr const char* name = "brittle";
  static constexpr bool stateful = true;
  struct State {
    unsigned char broken = 0;
  };

  static void declare_card_keys(Schema& card) { declare_break_keys(card); }
  static LawParameters from_card(const Body& body, double d) { return break_parameters(body, d); }

  static SpringResponse respond(const LawParameters& p, State& st, const BondDeformation& d) {
    SpringResponse r;
    if (!st.broken && bond_breaks(p, d)) {
      st.broken = 1;
      r.dissipated = stored_intact(d) - broken_bond_energy(d.delta, d.kn);
    }
    if (st.broken) {
      r.fn = broken_bond_force(d.delta, d.kn);
      r.shear_factor = 0.0;
    } else {
      r.fn = d.kn * d.delta;
    }
    return r;
  }
  static double stored_energy(const LawParameters&, const State& st, const BondDeformation& d) {
    return st.broken ? broken_bond_energy(d.delta, d.kn) : stored_intact(d);
  }
  static double damage(const State& st) { return st.broken ? 1.0 : 0.0; }

private:
  static double stored_intact(const BondDeformation& d) {
    return 0.5 * d.kn * d.delta * d.delta + 0.5 * d.ks * d.shear2;
  }
};

} // namespace sb::lattice
