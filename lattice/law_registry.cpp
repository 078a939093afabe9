// The bond laws by name: each law lives in its own header (law_*.hpp); this table is the only
// place that lists them.
#include "lattice/bond_group.hpp"
#include "lattice/law_brittle.hpp"
#include "lattice/law_elastic.hpp"
#include "lattice/law_hydro.hpp"
#include "lattice/law_hydro_rate.hpp"
#include "workbench/base/error.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <functional>
#include <utility>
#include <vector>

namespace sb::lattice {
namespace {

using Factory =
    std::function<std::unique_ptr<BondGroup>(std::size_t, std::size_t, const LawParameters&)>;

template <class Law> std::pair<std::string, Factory> entry() {
  return {Law::name, [](std::size_t b, std::size_t e, const LawParameters& p) {
            return std::unique_ptr<BondGroup>(new LawBondGroup<Law>(b, e, p));
          }};
}

// In the order the error messages list them.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> table = {
      entry<ElasticLaw>(), entry<BrittleLaw>(), entry<HydroLaw>(), entry<HydroRateLaw>()};
  return table;
}

auto find_law(const std::string& law) {
  return std::find_if(registry().begin(), registry().end(),
                      [&](const auto& e) { return e.first == law; });
}

} // namespace

bool is_known_law(const std::string& law) {
  return find_law(law) != registry().end();
}

std::string known_laws() {
  std::string s;
  for (const auto& e : registry())
    s += (s.empty() ? "" : ", ") + e.first;
  return s;
}

std::unique_ptr<BondGroup> make_bond_group(const std::string& law, std::size_t begin,
                                           std::size_t end, const LawParameters& p) {
  const auto it = find_law(law);
  if (it == registry().end())
    throw InputError(fmt::format("lattice law '{}': expected one of {}", law, known_laws()));
  return it->second(begin, end, p);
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
