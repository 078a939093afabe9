#include "workbench/cli/methods.hpp"

#include "workbench/error.hpp"

#include <fmt/format.h>

#ifdef SB_HAVE_LATTICE
#include "lattice/lattice_run.hpp"
#endif
#ifdef SB_HAVE_CONTINUUM
#include "continuum/continuum_run.hpp"
#endif

namespace sb::cli {
namespace {
#ifdef SB_HAVE_LATTICE
// The lattice as `check` shows it: sizes after porosity, the time step and, per body, the elastic
// constants the lattice actually has beside the card's.
std::string lattice_description(const nlohmann::json& j) {
  std::string out;
  out += fmt::format(
      "  lattice at d = {:.3f} mm, realization {} ({} alpha, {} shear): {} particles, {} bonds; "
      "dt = {:.4g} ns ({:.4g} ns in contact), about {} steps\n",
      j["particle_size_m"].get<double>() * 1e3, j["realization"].get<long>(),
      j["alpha_mode"].get<std::string>(), j["shear_form"].get<std::string>(),
      j["particles"].get<size_t>(), j["bonds"].get<size_t>(),
      j["time_step"]["dt_s"].get<double>() * 1e9, j["dt_in_contact_s"].get<double>() * 1e9,
      j["steps_estimate"].get<long>());
  out += fmt::format("    mean bond length {:.3f} mm, mean nearest spacing {:.3f} mm (requested "
                     "d = {:.3f} mm is the tet mesh size)\n",
                     j["mean_bond_length_m"].get<double>() * 1e3,
                     j["mean_nearest_spacing_m"].get<double>() * 1e3,
                     j["particle_size_m"].get<double>() * 1e3);
  const auto& por = j["porosity"];
  if (por["requested"].get<double>() > 0)
    out += fmt::format("    porosity {:.4f} achieved (requested {:.4f}) in {}: {} particles drawn, "
                       "{} mechanisms (fewer than 4 bonds or a flat star), {} dominating an "
                       "indefinite patch (negative shear springs) and {} in {} clusters cut off "
                       "by the pores removed with them\n",
                       por["achieved"].get<double>(), por["requested"].get<double>(),
                       por["bodies"].dump(), por["removed"].get<long>(),
                       por["mechanisms_removed"].get<long>(), por["indefinite_removed"].get<long>(),
                       por["detached_removed"].get<long>(), por["detached_clusters"].get<long>());
  for (const auto& b : j["bodies"]) {
    const auto& m = b["measured"];
    if (!m.contains("E_Pa")) continue;
    out += fmt::format(
        "    {:<9} {:<10} E {:.2f} GPa (card {:.2f}, {:+.2f} %), nu {:.3f} (card {:.3f})\n",
        b["name"].get<std::string>(), b["law"].get<std::string>(), m["E_Pa"].get<double>() * 1e-9,
        b["card"]["E_Pa"].get<double>() * 1e-9, 100 * m["E_error"].get<double>(),
        m["nu"].get<double>(), b["card"]["nu"].get<double>());
  }
  for (const auto& w : j["warnings"])
    out += fmt::format("  warning: {}\n", w.get<std::string>());
  return out;
}
#endif
} // namespace

const std::map<std::string, MethodEntry>& methods() {
  static const std::map<std::string, MethodEntry> table = [] {
    std::map<std::string, MethodEntry> t;
#ifdef SB_HAVE_LATTICE
    t["lattice"] = {[](const Scene& s, const RunContext& c) { return lattice::run(s, c); }, false,
                    [](const Scene& s, const std::filesystem::path& cache) {
                      return lattice_description(lattice::describe(s, cache));
                    },
                    [](const Scene& s) { return lattice::validate(s); }};
#endif
#ifdef SB_HAVE_CONTINUUM
    t["continuum"] = {[](const Scene& s, const RunContext& c) { return continuum::run(s, c); },
                      true, nullptr, [](const Scene& s) { return continuum::validate(s); }};
#endif
    return t;
  }();
  return table;
}

std::string method_names(bool distributed_only) {
  std::string s;
  for (const auto& [name, m] : methods())
    if (m.distributed || !distributed_only) s += (s.empty() ? "" : " | ") + name;
  return s.empty() ? "(none built)" : s;
}

const MethodEntry& method_entry(const std::string& name) {
  const auto& t = methods();
  const auto it = t.find(name);
  if (it == t.end())
    throw InputError(fmt::format("--method '{}': expected {}", name, method_names()));
  return it->second;
}

std::vector<std::string> chosen_methods(const std::string& method) {
  std::vector<std::string> chosen;
  if (method == "all") {
    for (const auto& [name, m] : methods())
      chosen.push_back(name);
    if (chosen.empty()) throw InputError("--method all: this build has no solver");
  } else {
    method_entry(method);
    chosen.push_back(method);
  }
  return chosen;
}

} // namespace sb::cli
