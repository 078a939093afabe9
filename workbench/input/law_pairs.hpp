// Which continuum law carries the same physics as which lattice law: the pairs a case names
// with one key (bodies.X.law) and `check` reports per body. A pair is the lattice law and the
// continuum law its card maps to (the same card keys, the same thresholds in strain: u* / d);
// `shockbench material` measures how far their curves are apart. Any other combination runs but
// is reported as "not counterparts": a difference between the methods there is physics, not
// discretization.
#pragma once

#include "workbench/input/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sb {

struct LawPair {
  std::string law;       // the name bodies.X.law takes (the lattice law's)
  std::string lattice;   // lattice_law
  std::string continuum; // continuum_law
};

const std::vector<LawPair>& law_pairs();
std::vector<std::string> law_pair_names();

/// The pair of bodies.X.law = `law`, or nullopt.
std::optional<LawPair> law_pair(const std::string& law);

/// True when the body's two laws are a pair.
bool laws_are_counterparts(const Body& body);

/// "hydro / rock (counterparts)" or "hydro / eos_j2 (not counterparts: ...)", for `check`.
std::string law_pair_description(const Body& body);

/// One warning per body whose two laws are not counterparts.
std::vector<std::string> law_pair_warnings(const Scene& scene);

} // namespace sb
