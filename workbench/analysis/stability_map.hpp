// The stability map of a scene (`shockbench stability`): each method run over pairs of axes of
// its numerical and physical settings (the lattice's dt safety, nu and shear form, impact
// velocity, porosity and particle size; the continuum's cfl, degree, viscosity and mesh size),
// every run classified by how it ended and what it measured. This file holds the grid, the
// classification and the tables; the CLI runs the grid (app/stability.cpp).
#pragma once

#include "workbench/input/scene.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb {

struct StabilityAxis {
  std::string key;   // a case key, or K1+K2 for keys that take one value together
  std::string label; // for the tables: "dt safety", "nu (every body)"
  std::vector<std::string> values;
};

/// One map: a method over the grid of two axes, the other settings at the case's values.
struct StabilityMap {
  std::string method;
  StabilityAxis x, y;
};

/// The maps of `scene`. Small (default): 2-3 values per axis, the case's own value among them
/// where the case has one; full: the ranges (d and h as 0.5 ... 4 of the case's).
std::vector<StabilityMap> stability_maps(const Scene& scene, bool full);

/// The largest particle speed an elastic plate impact can give in the scene's layer stack, m/s:
/// each transmission into a layer of lower impedance multiplies the particle velocity by at most
/// 2 Z1 / (Z1 + Z2) (the flyer's own velocity bounds the first layer's), a free surface by 2.
double elastic_speed_bound(const std::vector<double>& impedances, double impact_velocity);

/// How one run ended, from its exit code, its log (run.log: the warning and stop lines) and its
/// method summary (empty when it stopped). `speed_bound` in m/s.
struct StabilityOutcome {
  std::string outcome; // stable | warned | above_bound | stopped | refused | failed
  int exit_code = 0;
  double balance_error = 0, max_speed = 0, speed_bound = 0;
  bool finite = true; // no NaN / inf in the gauges or the energy
  long stop_step = -1;
  double stop_time_s = -1;
  std::string stop_body, stop_particle, why; // why: the stop / refusal line, or the warnings
};
StabilityOutcome classify_run(int exit_code, const std::string& log, const nlohmann::json& method,
                              const std::string& gauges_csv, double speed_bound);

/// stability.csv: one row per run (method, every axis' value, outcome and figures).
std::string stability_csv(const std::vector<nlohmann::json>& rows);
/// Each map as a Markdown table (one cell per run: outcome, balance error, max |v| / bound).
std::string stability_markdown(const std::vector<StabilityMap>& maps,
                               const std::vector<nlohmann::json>& rows);
/// report.html: the maps as coloured tables, then every run's stop or warning line.
std::string stability_html(const std::string& case_name, const std::vector<StabilityMap>& maps,
                           const std::vector<nlohmann::json>& rows);

} // namespace sb
