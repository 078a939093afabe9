#include "workbench/analysis/stability_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <regex>
#include <sstream>

namespace sb {
namespace {

std::string length_text(double metres) {
  return fmt::format("{:g} mm", metres * 1e3);
}
std::string number_text(double x) {
  return fmt::format("{:g}", x);
}

// The axis' values with the case's own value put in (sorted by the number they start with, so
// the map reads in order), unless it is there already.
std::vector<std::string> with_case_value(std::vector<std::string> values, const std::string& own) {
  if (!own.empty() && std::find(values.begin(), values.end(), own) == values.end()) {
    values.push_back(own);
    std::stable_sort(values.begin(), values.end(), [](const std::string& a, const std::string& b) {
      return std::atof(a.c_str()) < std::atof(b.c_str());
    });
  }
  return values;
}

std::vector<std::string> scaled_lengths(double own, std::initializer_list<double> factors) {
  std::vector<std::string> v;
  for (double f : factors)
    v.push_back(length_text(own * f));
  return v;
}

} // namespace

std::vector<StabilityMap> stability_maps(const Scene& scene, bool full) {
  const std::string v_case = fmt::format("{:g} m/s", scene.impact_velocity);
  std::string every_nu;
  for (const auto& b : scene.bodies)
    every_nu += (every_nu.empty() ? "" : "+") + ("bodies." + b.name + ".nu");
  const auto pick = [full](std::vector<std::string> small, std::vector<std::string> all) {
    return full ? all : small;
  };
  const double d = scene.lattice.particle_size, h = scene.continuum.mesh_size;
  std::vector<StabilityMap> maps;
  maps.push_back({"lattice",
                  {"lattice.dt_safety", "dt safety",
                   with_case_value(pick({"1"}, {"0.25", "0.5", "0.75", "1"}),
                                   number_text(scene.lattice.dt_safety))},
                  {"impact.velocity", "impact velocity",
                   with_case_value(pick({"100 m/s", "3000 m/s"},
                                        {"100 m/s", "500 m/s", "1000 m/s", "2000 m/s", "3000 m/s"}),
                                   v_case)}});
  maps.push_back({"lattice",
                  {every_nu, "nu (every body)",
                   pick({"0", "0.25", "0.45"}, {"0", "0.1", "0.2", "0.3", "0.36", "0.4", "0.45"})},
                  {"lattice.shear", "shear form", {"conservative", "paper"}}});
  maps.push_back({"lattice",
                  {"lattice.porosity", "porosity",
                   with_case_value(pick({"0.3"}, {"0", "0.1", "0.2", "0.3"}),
                                   number_text(scene.lattice.porosity))},
                  {"lattice.particle_size", "particle size d",
                   full ? scaled_lengths(d, {0.5, 1, 2, 4}) : scaled_lengths(d, {1, 2})}});
  maps.push_back({"continuum",
                  {"continuum.cfl", "cfl",
                   with_case_value(pick({"1"}, {"0.25", "0.5", "0.75", "0.9", "1"}),
                                   number_text(scene.continuum.cfl))},
                  {"continuum.degree", "degree", {"1", "2"}}});
  maps.push_back({"continuum",
                  {"continuum.viscosity", "bulk viscosity", {"true", "false"}},
                  {"continuum.mesh_size", "mesh size h",
                   full ? scaled_lengths(h, {0.5, 1, 2}) : scaled_lengths(h, {1, 2})}});
  return maps;
}

double elastic_speed_bound(const std::vector<double>& impedances, double impact_velocity) {
  double factor = 2; // the free surface at the end of the stack
  for (std::size_t i = 1; i + 1 < impedances.size(); ++i) {
    const double z1 = impedances[i], z2 = impedances[i + 1];
    if (z2 < z1) factor *= 2 * z1 / (z1 + z2);
  }
  return factor * std::abs(impact_velocity);
}

StabilityOutcome classify_run(int exit_code, const std::string& log, const nlohmann::json& method,
                              const std::string& gauges_csv, double speed_bound) {
  StabilityOutcome o;
  o.exit_code = exit_code;
  o.speed_bound = speed_bound;
  std::vector<std::string> warnings;
  std::string last_line;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("shockbench: warning: ", 0) == 0) warnings.push_back(line.substr(21));
    if (line.rfind("shockbench: ", 0) == 0 && line.rfind("shockbench: warning", 0) != 0)
      last_line = line;
  }
  // Any cell of the gauges that is not a finite number (strtod reads "nan" and "inf" too).
  std::string cell;
  std::istringstream rows(gauges_csv);
  std::getline(rows, cell); // the header
  for (std::string row; std::getline(rows, row);) {
    std::istringstream cells(row);
    while (std::getline(cells, cell, ','))
      if (!std::isfinite(std::strtod(cell.c_str(), nullptr))) o.finite = false;
  }
  if (exit_code == 0) {
    o.balance_error = method.value("/energy/balance_error"_json_pointer, 0.0);
    o.max_speed = method.value("max_speed_m_s", 0.0);
    o.finite = o.finite && std::isfinite(o.balance_error) && std::isfinite(o.max_speed);
    if (!o.finite)
      o.outcome = "failed";
    else if (o.max_speed > speed_bound)
      o.outcome = "above_bound";
    else
      o.outcome = warnings.empty() ? "stable" : "warned";
    for (const auto& w : warnings)
      o.why += (o.why.empty() ? "" : " | ") + w;
    return o;
  }
  o.why = last_line.empty() ? "no message (see run.log)" : last_line;
  if (exit_code == 2) {
    o.outcome = "refused";
    return o;
  }
  // "lattice: unstable at step S (t = T us): particle P (...) ... in body 'B'";
  // "continuum: unstable at step S (t = T s): ... at (x, y, z) m".
  static const std::regex where(R"(unstable at step (\d+) \(t = ([0-9.eE+-]+) (us|s)\))");
  static const std::regex particle(R"(particle (\d+))"), body(R"(in body '([^']+)')"),
      point(R"( at (\([^)]+\) m))");
  std::smatch m;
  if (exit_code == 3 && std::regex_search(last_line, m, where)) {
    o.outcome = "stopped";
    o.stop_step = std::stol(m[1]);
    o.stop_time_s = std::stod(m[2]) * (m[3] == "us" ? 1e-6 : 1.0);
    if (std::regex_search(last_line, m, particle)) o.stop_particle = m[1];
    if (std::regex_search(last_line, m, body)) o.stop_body = m[1];
    if (o.stop_particle.empty() && std::regex_search(last_line, m, point)) o.stop_particle = m[1];
    return o;
  }
  // Exit 3 without a "where" (a calibration that did not converge, ...) still says why; any
  // other exit (a crash) is what the map exists to find.
  o.outcome = exit_code == 3 ? "stopped" : "failed";
  return o;
}

} // namespace sb
