// What every solver (lattice, continuum) takes and returns, so the CLI names no concrete method.
#pragma once

#include "workbench/input/scene.hpp"
#include "workbench/output/gauge_record.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace sb {

struct RunContext {
  std::filesystem::path out_dir;   // the method writes into out_dir (e.g. DIR/lattice/)
  std::filesystem::path cache_dir; // mesh cache
  int threads = 1;
  bool progress = true; // progress line on stderr (step, simulated time, ETA)
};

struct MethodResult {
  std::string method; // "lattice" | "continuum" | "exact"
  GaugeRecord gauges;
  GaugeRecord impact_face; // one column, "impact_face": contact force / face area (model.hpp)
  nlohmann::json summary;  // wall_time_s, steps, dt_s, sizes, energy balance ...
};

} // namespace sb
