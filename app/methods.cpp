#include "app/methods.hpp"

#include "workbench/base/error.hpp"

#include <fmt/format.h>

#include "continuum/continuum_run.hpp"
#include "coupling/coupled_run.hpp"
#include "lattice/lattice_run.hpp"

namespace sb::cli {
const std::map<std::string, MethodEntry>& methods() {
  static const std::map<std::string, MethodEntry> table = [] {
    std::map<std::string, MethodEntry> t;
    t["lattice"] = {[](const Scene& s, const RunContext& c) { return lattice::run(s, c); }, false,
                    [](const Scene& s, const std::filesystem::path& cache) {
                      return lattice::describe_text(s, cache);
                    },
                    [](const Scene& s) { return lattice::validate(s); }};
    t["continuum"] = {[](const Scene& s, const RunContext& c) { return continuum::run(s, c); },
                      true, nullptr, [](const Scene& s) { return continuum::validate(s); }};
    // The handoff: both methods' laws are read by their own entries' validate in `check`.
    t["coupled"] = {[](const Scene& s, const RunContext& c) { return coupling::run(s, c); }, false,
                    nullptr,
                    [](const Scene& s) {
                      if (s.coupling) coupling::validate(s);
                      return std::vector<std::string>{};
                    },
                    [](const Scene& s) {
                      return s.coupling ? std::string()
                                        : fmt::format("the case {} has no [coupling] table",
                                                      s.case_file.string());
                    }};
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

std::vector<std::string> chosen_methods(const std::string& method, const Scene& s) {
  std::vector<std::string> chosen;
  const auto why_not = [&](const MethodEntry& m) {
    return m.unavailable ? m.unavailable(s) : std::string();
  };
  if (method == "all") {
    for (const auto& [name, m] : methods())
      if (why_not(m).empty()) chosen.push_back(name);
  } else {
    const std::string why = why_not(method_entry(method));
    if (!why.empty()) throw InputError(fmt::format("--method {}: {}", method, why));
    chosen.push_back(method);
  }
  return chosen;
}

} // namespace sb::cli
