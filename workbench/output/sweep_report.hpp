// The studies a sweep serves and their report: Hugoniot (Us-up fit, strength vs particle
// velocity), resolution (error vs size, observed order, run time against error), porosity.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb {

/// From the sweep rows: "hugoniot" (when impact.velocity varies; grouped by the other axes),
/// "resolution" (when lattice.particle_size or continuum.mesh_size varies).
nlohmann::json
sweep_studies(const std::vector<nlohmann::json>& rows,
              const std::vector<std::pair<std::string, std::vector<std::string>>>& axes);

/// sweep.csv: one row per run, the union of the rows' keys as columns (in the rows' key order),
/// text quoted where it holds a comma, a quote or a line break (RFC 4180).
std::string sweep_csv(const std::vector<nlohmann::json>& rows);

/// The printed table of a sweep summary.
std::string sweep_table(const nlohmann::json& summary);

/// dir/report.html and dir/plots/*.{png,svg} for a sweep summary.
void write_sweep_report(const std::filesystem::path& dir, const nlohmann::json& summary);

} // namespace sb
