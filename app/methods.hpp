// The methods this build has, by name. The CLI loops over this table and names no concrete solver.
#pragma once

#include "workbench/run/method.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sb::cli {

struct MethodEntry {
  std::function<MethodResult(const Scene&, const RunContext&)> run;
  bool distributed; // runs on every rank of an MPI launch (mpirun -np N shockbench run ...)
  /// Lines `check` prints for this method: the discretisation the scene gets (sizes, time step,
  /// measured constants), without running it. Empty when the method has nothing beyond its mesh.
  std::function<std::string(const Scene&, const std::filesystem::path& cache_dir)> describe;
  /// Reads every law parameter the method needs and checks its size against the bodies (throws
  /// InputError naming the key), before any method of a run starts and in `check`; returns the
  /// method's warnings.
  std::function<std::vector<std::string>(const Scene&)> validate;
  /// Why the scene cannot run this method (empty: it can); nullptr: every scene can.
  std::function<std::string(const Scene&)> unavailable = nullptr;
};

const std::map<std::string, MethodEntry>& methods();

/// "continuum | lattice" (the methods of this build), for messages; with `distributed_only`
/// the ones that run on every rank of an MPI launch.
std::string method_names(bool distributed_only = false);
/// The entry of `name`; throws InputError naming the methods of this build.
const MethodEntry& method_entry(const std::string& name);
/// The methods `--method` names for scene `s`: one, or every one `s` can run for "all". Throws
/// InputError for a method the build lacks or the scene cannot run.
std::vector<std::string> chosen_methods(const std::string& method, const Scene& s);

} // namespace sb::cli
