// The lattice's bond laws by name: the one list of them (LatticeLaws below). Each law is one
// header, law_<name>.hpp, a struct with
//   name, stateful, State                    its case-file name and per-bond history
//   from_card(body, d) -> LawParameters      reads its parameters from the body's card
//   respond(p, state, deformation)           the spring's force (its kernel)
//   stored_energy(p, state, deformation), damage(state)
// and optionally `linear` (the fused normal-spring pass may run it), `guards_negative_shear` with
// yielded(state), and tangent_ratio(p) (its stable-step contribution: the largest tangent
// stiffness over k_n; 1 when absent). Adding a law: its header and its name in LatticeLaws.
// The continuum keeps its laws the same way (continuum/law_registry.hpp).
#pragma once

#include "lattice/bond_group.hpp"
#include "lattice/law_brittle.hpp"
#include "lattice/law_elastic.hpp"
#include "lattice/law_hydro.hpp"
#include "lattice/law_hydro_rate.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/law_catalog.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sb::lattice {

template <class... Laws> struct LawList {
  static std::vector<std::string> names() { return {Laws::name...}; }

  /// What the input layer learns of each law (law_catalog.hpp): its name, counterpart, card keys.
  static std::vector<sb::LawDeclaration> declarations(sb::LawMethod method) {
    return sb::law_declarations<Laws...>(method);
  }

  static bool known(const std::string& law) { return ((law == Laws::name) || ...); }

  static std::string known_list() {
    std::string s;
    for (const auto& n : names())
      s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  /// The parameters of `law` for `body` (Law::from_card). Throws InputError.
  static LawParameters from_card(const std::string& law, const Body& body, double d) {
    LawParameters p;
    const bool found = ((law == Laws::name ? (p = Laws::from_card(body, d), true) : false) || ...);
    if (!found) throw_unknown("bodies." + body.name + ".lattice_law", law);
    return p;
  }

  /// A group of `law` over bonds [begin, end). Throws InputError for an unknown law.
  static std::unique_ptr<BondGroup> make_group(const std::string& law, std::size_t begin,
                                               std::size_t end, const LawParameters& p) {
    std::unique_ptr<BondGroup> g;
    ((law == Laws::name ? (g = std::make_unique<LawBondGroup<Laws>>(begin, end, p), true)
                        : false) ||
     ...);
    if (!g) throw_unknown("lattice law", law);
    return g;
  }

private:
  [[noreturn]] static void throw_unknown(const std::string& what, const std::string& law) {
    throw InputError(what + " = '" + law + "': expected one of " + known_list());
  }
};

// In the order the error messages list them.
using LatticeLaws = LawList<ElasticLaw, BrittleLaw, HydroLaw, HydroRateLaw>;

} // namespace sb::lattice
