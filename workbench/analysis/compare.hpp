// Differences between methods and the exact reference: the numbers `shockbench compare` prints
// and report.html shows. Works on summary.json, so a finished run can be compared again.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sb {

/// The number at `key` of a JSON object, if there is one.
std::optional<double> number_at(const nlohmann::json& j, const std::string& key);

/// Quantities compared per gauge (keys of summary.json's per-gauge figures).
const std::vector<std::string>& compared_gauge_quantities();
/// Quantities compared between consecutive gauges (wave speed, Hugoniot point).
const std::vector<std::string>& compared_pair_quantities();

/// Figures of every source in `summary`: "exact" (from summary.exact.figures) and each method.
std::vector<std::string> sources(const nlohmann::json& summary);

/// {"gauges": {g: {q: {"a-b": {"abs": .., "pct": ..}}}}, "between_gauges": [...]} for the pairs
/// lattice-continuum, lattice-exact, continuum-exact (whichever exist). pct is relative to b.
nlohmann::json differences(const nlohmann::json& summary);

/// A value of summary.json shown with the unit its key names (suffix _s, _Pa, _m_per_s; wall_time_s
/// and dt_s get their own scale). `micro` spells the micro prefix ("u" in text, "&micro;" in HTML).
std::string display_quantity(const std::string& key, double value, const char* micro = "u");

/// The printed table: per gauge and quantity, each source's value and the differences.
std::string comparison_table(const nlohmann::json& summary);

} // namespace sb
