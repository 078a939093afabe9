// The methods this build has, by name. The CLI loops over this table and names no concrete solver.
#pragma once

#include "workbench/method.hpp"

#include <functional>
#include <map>
#include <string>

namespace sb::cli {

struct MethodEntry {
  std::function<MethodResult(const Scene&, const RunContext&)> run;
  std::string mesh_kind; // "tetrahedral" | "hexahedral"
};

const std::map<std::string, MethodEntry>& methods();

} // namespace sb::cli
