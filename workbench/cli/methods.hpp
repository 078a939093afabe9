// The methods this build has, by name. The CLI loops over this table and names no concrete solver.
#pragma once

#include "workbench/method.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace sb::cli {

struct MethodEntry {
  std::function<MethodResult(const Scene&, const RunContext&)> run;
  std::string mesh_kind; // "tetrahedral" | "hexahedral"
  bool distributed;      // runs on every rank of an MPI launch (mpirun -np N shockbench run ...)
  /// Lines `check` prints for this method: the discretisation the scene gets (sizes, time step,
  /// measured constants), without running it. Empty when the method has nothing beyond its mesh.
  std::function<std::string(const Scene&, const std::filesystem::path& cache_dir)> describe;
};

const std::map<std::string, MethodEntry>& methods();

} // namespace sb::cli
