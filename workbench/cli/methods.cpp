#include "workbench/cli/methods.hpp"

#ifdef SB_HAVE_LATTICE
#include "lattice/lattice_run.hpp"
#endif
#ifdef SB_HAVE_CONTINUUM
#include "continuum/continuum_run.hpp"
#endif

namespace sb::cli {

const std::map<std::string, MethodEntry>& methods() {
  static const std::map<std::string, MethodEntry> table = [] {
    std::map<std::string, MethodEntry> t;
#ifdef SB_HAVE_LATTICE
    t["lattice"] = {[](const Scene& s, const RunContext& c) { return lattice::run(s, c); },
                    "tetrahedral"};
#endif
#ifdef SB_HAVE_CONTINUUM
    t["continuum"] = {[](const Scene& s, const RunContext& c) { return continuum::run(s, c); },
                      "hexahedral"};
#endif
    return t;
  }();
  return table;
}

} // namespace sb::cli
