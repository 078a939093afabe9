#include "lattice/law_registry.hpp"

namespace sb::lattice {
namespace {
// The lattice's laws, announced to the input layer before main() runs, so that the case schema's
// names and the card's keys come from LatticeLaws (the programs link this library whole:
// sb_link_methods in CMakeLists.txt).
[[maybe_unused]] const bool registered =
    sb::register_laws(LatticeLaws::declarations(sb::LawMethod::lattice));
} // namespace

bool is_known_law(const std::string& law) {
  return LatticeLaws::known(law);
}

std::string known_laws() {
  return LatticeLaws::known_list();
}

LawParameters resolve_law_parameters(const Body& body, const std::string& law, double d,
                                     ThresholdMode thresholds) {
  LawParameters p = LatticeLaws::from_card(law, body, d);
  if (strain_thresholds(thresholds)) p.threshold_per_length = 1.0 / d;
  return p;
}

std::unique_ptr<BondGroup> make_bond_group(const std::string& law, std::size_t begin,
                                           std::size_t end, const LawParameters& p) {
  return LatticeLaws::make_group(law, begin, end, p);
}

std::vector<std::unique_ptr<BondGroup>> make_bond_groups(const Lattice& L,
                                                         const std::vector<std::string>& law,
                                                         const std::vector<LawParameters>& params) {
  std::vector<std::unique_ptr<BondGroup>> groups;
  for (const auto& r : L.groups)
    groups.push_back(make_bond_group(law.at(r.body), r.begin, r.end, params.at(r.body)));
  return groups;
}

} // namespace sb::lattice
