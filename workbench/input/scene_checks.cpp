#include "workbench/input/scene_checks.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb {
namespace {

// The smallest of a body's thickness (along the impact axis) and its lateral size.
double smallest_dimension(const Body& b) {
  return std::min(b.z_max - b.z_min, 2.0 * b.lateral_extent);
}

} // namespace

void refuse_impossible_scene(const Scene& s) {
  const std::string label = s.case_file.string();
  // The coupled run weights the lattice's bonds in the overlap, and a pair force (H_i g_ij) mixes
  // the weights of every bond at a particle, so no one weight divides it out (bond_gauge.hpp).
  if (s.coupling && s.lattice.gauge_force == GaugeForce::pair)
    throw InputError(fmt::format("{}: key 'lattice.gauge_force' = \"pair\": a case with "
                                 "[coupling] weights the lattice's bonds in the overlap, which a "
                                 "pair force cannot divide out; expected \"spring\"",
                                 label));
  const int fi = s.body_index(s.flyer);
  if (fi >= 0) {
    const Body& f = s.bodies[static_cast<size_t>(fi)];
    const double tol = 1e-9 * std::max(1e-3, f.z_max - f.z_min);
    for (const auto& b : s.bodies) {
      if (b.name == s.flyer) continue;
      if (b.z_min <= f.z_max + tol && b.z_max >= f.z_min - tol) {
        const auto gap = s.geometry_parameters.find("gap");
        throw InputError(fmt::format(
            "{}: the flyer '{}' (z {:.4g} ... {:.4g} mm) {} body '{}' (z {:.4g} ... {:.4g} mm){}: "
            "expected a gap > 0 between them",
            label, f.name, f.z_min * 1e3, f.z_max * 1e3,
            b.z_min < f.z_max - tol ? "overlaps" : "touches", b.name, b.z_min * 1e3, b.z_max * 1e3,
            gap != s.geometry_parameters.end()
                ? fmt::format(" (geometry.parameters.gap = {:g} mm)", gap->second)
                : ""));
      }
    }
  }
}

std::vector<std::string> resolution_warnings(const Scene& s, const std::string& key, double size,
                                             const std::string& what) {
  std::vector<std::string> w;
  for (const auto& b : s.bodies) {
    const double dim = smallest_dimension(b);
    if (!(dim > 0)) continue;
    if (size > dim * (1 + 1e-9))
      throw InputError(fmt::format("{}: key '{}' = {:.4g} mm: larger than body '{}' ({:.4g} mm in "
                                   "its smallest dimension); expected at most {:.4g} mm, and "
                                   "{:.4g} mm or less to resolve it",
                                   s.case_file.string(), key, size * 1e3, b.name, dim * 1e3,
                                   dim * 1e3, dim / kResolutionWarnRatio * 1e3));
    if (size > dim / kResolutionWarnRatio * (1 + 1e-9))
      w.push_back(fmt::format("{} = {:.4g} mm: body '{}' is {:.4g} mm in its smallest dimension, "
                              "{:.2g} sizes across (fewer than {:g}: few {} carry the waves in it)",
                              key, size * 1e3, b.name, dim * 1e3, dim / size, kResolutionWarnRatio,
                              what));
  }
  return w;
}

} // namespace sb
