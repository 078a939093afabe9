#include "workbench/run/material_path.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb {

StrainPathKind parse_strain_path(const std::string& text, const std::string& key) {
  if (text == "uniaxial_strain") return StrainPathKind::uniaxial_strain;
  if (text == "hydrostatic") return StrainPathKind::hydrostatic;
  if (text == "shear") return StrainPathKind::shear;
  throw InputError(
      fmt::format("{} '{}': expected uniaxial_strain | hydrostatic | shear", key, text));
}

std::string strain_path_name(StrainPathKind kind) {
  switch (kind) {
  case StrainPathKind::uniaxial_strain:
    return "uniaxial_strain";
  case StrainPathKind::hydrostatic:
    return "hydrostatic";
  case StrainPathKind::shear:
    return "shear";
  }
  return "?";
}

std::array<double, 9> path_gradient(StrainPathKind kind) {
  std::array<double, 9> G{};
  switch (kind) {
  case StrainPathKind::uniaxial_strain:
    G[8] = -1.0;
    break;
  case StrainPathKind::hydrostatic:
    G[0] = G[4] = G[8] = -1.0 / 3.0;
    break;
  case StrainPathKind::shear:
    G[2] = G[6] = 0.5;
    break;
  }
  return G;
}

StrainSchedule strain_schedule(double peak, double rate, int steps) {
  if (!(peak > 0) || !std::isfinite(peak))
    throw InputError(fmt::format("--strain {}: expected a strain > 0", peak));
  if (!(rate > 0) || !std::isfinite(rate))
    throw InputError(fmt::format("--rate {} /s: expected a strain rate > 0", rate));
  if (steps < 1) throw InputError(fmt::format("steps per leg {}: expected >= 1", steps));
  StrainSchedule s;
  for (int k = 0; k <= 2 * steps; ++k) {
    const double path = peak * k / steps; // strain travelled so far
    s.time.push_back(path / rate);
    s.strain.push_back(k <= steps ? path : 2.0 * peak - path);
  }
  return s;
}

double pressure(const StressVoigt& s) {
  return -(s[0] + s[1] + s[2]) / 3.0;
}

double equivalent_shear_stress(const StressVoigt& s) {
  const double p = -pressure(s);
  const double dxx = s[0] - p, dyy = s[1] - p, dzz = s[2] - p;
  const double J2 =
      0.5 * (dxx * dxx + dyy * dyy + dzz * dzz) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  return std::sqrt(3.0 * J2);
}

double path_stress(StrainPathKind kind, const StressVoigt& s) {
  switch (kind) {
  case StrainPathKind::uniaxial_strain:
    return -s[2];
  case StrainPathKind::hydrostatic:
    return pressure(s);
  case StrainPathKind::shear:
    return s[4];
  }
  return 0;
}

double curve_difference(StrainPathKind kind, const std::vector<MaterialSample>& a,
                        const std::vector<MaterialSample>& b) {
  if (a.size() != b.size() || a.empty())
    throw InputError(fmt::format("material curves of {} and {} points: expected the same schedule",
                                 a.size(), b.size()));
  double diff = 0, scale = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff =
        std::max(diff, std::abs(path_stress(kind, a[k].stress) - path_stress(kind, b[k].stress)));
    scale = std::max(scale, std::abs(path_stress(kind, b[k].stress)));
  }
  return scale > 0 ? diff / scale : diff;
}

} // namespace sb
