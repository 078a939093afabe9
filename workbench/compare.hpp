// Differences between methods and the exact reference: the numbers `shockbench compare` prints
// and report.html shows. Works on summary.json, so a finished run can be compared again.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb {

/// Quantities compared per gauge (keys of summary.json's per-gauge figures).
const std::vector<std::string>& compared_gauge_quantities();
/// Quantities compared between consecutive gauges (wave speed, Hugoniot point).
const std::vector<std::string>& compared_pair_quantities();

/// Figures of every source in `summary`: "exact" (from summary.exact.figures) and each method.
std::vector<std::string> sources(const nlohmann::json& summary);

/// {"gauges": {g: {q: {"a-b": {"abs": .., "pct": ..}}}}, "between_gauges": [...]} for the pairs
/// lattice-continuum, lattice-exact, continuum-exact (whichever exist). pct is relative to b.
nlohmann::json differences(const nlohmann::json& summary);

/// The printed table: per gauge and quantity, each source's value and the differences.
std::string comparison_table(const nlohmann::json& summary);

} // namespace sb
