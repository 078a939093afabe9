#include "workbench/input/law_pairs.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/dlsm_card_keys.hpp"
#include "workbench/input/law_catalog.hpp"
#include "workbench/input/material.hpp"
#include "workbench/physics/hugoniot_stiffening.hpp"
#include "workbench/reference/impedance.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace sb {

// A continuum law names its counterpart (law_catalog.hpp): the pairs are those names.
const std::vector<LawPair>& law_pairs() {
  static const std::vector<LawPair> pairs = [] {
    std::vector<LawPair> p;
    const auto lattice = registered_law_names(LawMethod::lattice);
    for (const auto& law : registered_laws()) {
      if (law.method != LawMethod::continuum || law.counterpart.empty()) continue;
      if (std::find(lattice.begin(), lattice.end(), law.counterpart) == lattice.end())
        throw std::logic_error("law_pairs: continuum law '" + law.name + "' names counterpart '" +
                               law.counterpart + "', which is no registered lattice law");
      p.push_back({law.counterpart, law.counterpart, law.name});
    }
    return p;
  }();
  return pairs;
}

std::vector<std::string> law_pair_names() {
  std::vector<std::string> names;
  for (const auto& p : law_pairs())
    names.push_back(p.law);
  return names;
}

std::optional<LawPair> law_pair(const std::string& law) {
  for (const auto& p : law_pairs())
    if (p.law == law) return p;
  return std::nullopt;
}

bool laws_are_counterparts(const Body& b) {
  const auto& P = law_pairs();
  return std::any_of(P.begin(), P.end(), [&](const LawPair& p) {
    return p.lattice == b.lattice_law && p.continuum == b.continuum_law;
  });
}

namespace {
std::string counterpart_of(const std::string& lattice_law) {
  for (const auto& p : law_pairs())
    if (p.lattice == lattice_law) return p.continuum;
  return "?";
}

// The laws that read lattice.hugoniot_stress: the hydro springs and their continuum counterparts.
bool reads_hugoniot_stress(const std::string& law) {
  return law == "hydro" || law == "hydro_rate" || law == "rock" || law == "rock_rate";
}
} // namespace

std::string law_pair_description(const Body& b) {
  const auto top = b.material.law_constant("lattice.hugoniot_stress");
  const bool lat = reads_hugoniot_stress(b.lattice_law),
             con = reads_hugoniot_stress(b.continuum_law);
  std::string hugoniot;
  if (top && (lat || con))
    hugoniot = fmt::format(", following the card's Hugoniot to {:.4g} GPa{}", *top * 1e-9,
                           lat && con ? ""
                           : lat      ? " in the lattice only"
                                      : " in the continuum only");
  if (laws_are_counterparts(b))
    return fmt::format("{} / {} (counterparts){}", b.lattice_law, b.continuum_law, hugoniot);
  return fmt::format("{} / {} (not counterparts: the lattice law's is {}){}", b.lattice_law,
                     b.continuum_law, counterpart_of(b.lattice_law), hugoniot);
}

namespace {
// The seed's ideal elasto-plastic springs (copper: beta 0) cap each spring's force, and so the
// stress the body carries in uniaxial strain (its pressure too: a spring's yield is a volume
// change): a flyer or target whose cap lies below the impact's elastic match flows at the impact.
// The flyer and the body it strikes, with their elastic impact stress. The static
// `hydro` law only: the rate law's yield rises with the strain rate. `bond_length`: the length the
// card's raw deformations refer to.
void warn_capped_springs(const Scene& s, double bond_length, std::vector<std::string>& w) {
  const int f = s.body_index(s.flyer);
  if (f < 0 || !(s.impact_velocity > 0)) return;
  const Body& flyer = s.bodies[static_cast<std::size_t>(f)];
  const Body* target = nullptr;
  for (const auto& b : s.bodies)
    if (b.name != s.flyer && (!target || b.z_min < target->z_min)) target = &b;
  if (!target) return;
  const auto impedance = [](const Body& b) {
    return acoustic_impedance(b.material.density,
                              longitudinal_wave_speed(b.elastic, b.material.density));
  };
  const double match =
      elastic_impact(impedance(flyer), impedance(*target), s.impact_velocity).stress;
  for (const Body* b : {&flyer, target}) {
    if (b->lattice_law != "hydro" || b->material.law_constant("lattice.hugoniot_stress")) continue;
    double cap = 0;
    try {
      const TriLinearStrains tri = hydro_strains(*b, bond_length, "");
      cap = bundle_uniaxial_cap(BundleConstants::from_young(b->elastic.E, b->elastic.nu), tri);
    } catch (const InputError&) { // a missing law key: the law's own check says so
      continue;
    }
    if (cap < match)
      w.push_back(fmt::format(
          "bodies.{}: the springs of lattice law 'hydro' go flat at their yield (beta_c2 = 0, no "
          "positive shear springs), so it carries at most {:.3g} GPa in uniaxial strain, below "
          "the impact's elastic match of {:.3g} GPa: it flows at the impact (its pressure is "
          "capped too); lattice.hugoniot_stress on its card gives its springs the card's "
          "Hugoniot",
          b->name, cap * 1e-9, match * 1e-9));
  }
}
} // namespace

std::vector<std::string> law_pair_warnings(const Scene& s) {
  std::vector<std::string> w;
  for (const auto& b : s.bodies)
    if (!laws_are_counterparts(b))
      w.push_back(fmt::format("bodies.{}: lattice law '{}' and continuum law '{}' are not "
                              "counterparts (the lattice law's is '{}'): a difference between "
                              "the methods there is a difference of physics",
                              b.name, b.lattice_law, b.continuum_law,
                              counterpart_of(b.lattice_law)));
  for (const auto& b : s.bodies)
    if (b.material.law_constant("lattice.hugoniot_stress") &&
        !(reads_hugoniot_stress(b.lattice_law) && reads_hugoniot_stress(b.continuum_law)))
      w.push_back(
          fmt::format("bodies.{}: lattice.hugoniot_stress is read by the hydro, "
                      "hydro_rate, rock and rock_rate laws only: laws '{}' / '{}' leave "
                      "{} of it",
                      b.name, b.lattice_law, b.continuum_law,
                      reads_hugoniot_stress(b.lattice_law) || reads_hugoniot_stress(b.continuum_law)
                          ? "one method"
                          : "both methods"));
  // The pairs turn the card's raw deformations into the same strains only when the continuum
  // divides them by the lattice's mean bond length; with strain thresholds the lattice refers
  // them to continuum.bond_length itself (lattice/law_parameters.hpp), so they always agree.
  const double lattice_bond = mean_bond_length(s.lattice.particle_size);
  warn_capped_springs(
      s, strain_thresholds(s.lattice.thresholds) ? s.continuum.bond_length : lattice_bond, w);
  if (!strain_thresholds(s.lattice.thresholds) &&
      std::abs(s.continuum.bond_length / lattice_bond - 1) > 1e-3)
    for (const auto& b : s.bodies) {
      const auto& c = b.material;
      const bool uses_raw = c.law_constant("lattice.un_star") ||
                            c.law_constant("lattice.us_star") || c.law_constant("lattice.uc1") ||
                            c.law_constant("lattice.uc2");
      if (laws_are_counterparts(b) && b.lattice_law != "elastic" && uses_raw)
        w.push_back(fmt::format(
            "bodies.{}: continuum.bond_length = {:.4g} mm but the lattice's bonds are about "
            "{:.4g} mm (1.28 x lattice.particle_size): the card's raw lattice deformations give "
            "the continuum law {:.3f} x the lattice's yield and break strains",
            b.name, s.continuum.bond_length * 1e3, lattice_bond * 1e3,
            lattice_bond / s.continuum.bond_length));
    }
  return w;
}

} // namespace sb
