// Runs a grid of scenes as child processes (`shockbench run ... --quiet`), up to `jobs` at a time,
// skipping points whose resolved scene is unchanged since a finished earlier run. Each finished
// run leaves <run>/done, so an interrupted sweep keeps what it finished and resumes.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb::cli {

struct SweepJob {
  std::vector<std::pair<std::string, std::string>> point; // varied key -> value text
  std::vector<std::string> overrides;                     // every --set of this run
  std::string method;
  long realizations = 1;     // lattice: an ensemble of this many realizations per point
  std::filesystem::path dir; // runs/<method>-<hash of the resolved scene>
};

/// Splits "KEY=V1,V2,..." into the key and its values. Throws InputError. KEY may link several
/// keys that take the same value: "bodies.marble1.elastic_set+bodies.marble2.elastic_set=...".
std::pair<std::string, std::vector<std::string>> parse_vary(const std::string& vary);

/// The keys of a (possibly linked, '+'-joined) sweep axis.
std::vector<std::string> linked_keys(const std::string& key);

/// Runs (or reuses) every job; returns each job's summary.json (method section) with
/// "max_rss_MiB" added.
std::vector<nlohmann::json> run_sweep_jobs(const std::vector<SweepJob>& jobs,
                                           const std::filesystem::path& case_file,
                                           const std::filesystem::path& cache_dir, int parallel);

} // namespace sb::cli
