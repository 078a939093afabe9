#include "app/methods.hpp"

#include "workbench/base/error.hpp"

#include <fmt/format.h>

#include "continuum/continuum_run.hpp"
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
