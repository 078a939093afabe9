// Runs a grid of scenes as child processes (`shockbench run ... --quiet`), up to `jobs` at a time,
// skipping points whose resolved scene is unchanged since a finished earlier run. Each finished
// run leaves <run>/done, so an interrupted sweep keeps what it finished and resumes.
#pragma once

#include "workbench/input/scene.hpp"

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

/// What a finished run depends on, as a hash: the resolved scene, the text of every file it was
/// read from (case, .geo, cards, experiment), the method, the ensemble size and the executable.
std::string reuse_key(const Scene& scene, const std::string& method, long realizations);

/// Runs (or reuses) every job; returns each job's summary.json (method section) with
/// "max_rss_MiB" and "exit_code" (0) added. A run that exits non-zero stops the sweep (its other
/// runs are ended), unless `failures_are_results`: then it is kept, and its entry is
/// {"exit_code": c} (128 + the signal for a run killed by one).
std::vector<nlohmann::json> run_sweep_jobs(const std::vector<SweepJob>& jobs,
                                           const std::filesystem::path& case_file,
                                           const std::filesystem::path& cache_dir, int parallel,
                                           bool failures_are_results = false);

} // namespace sb::cli
