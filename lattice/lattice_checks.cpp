#include "lattice/lattice_checks.hpp"

#include "workbench/input/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace sb::lattice {
namespace {

// Time until the flyer's front meets the nearest body ahead of it (0 when it already does).
double time_to_contact(const Scene& s) {
  if (s.body_index(s.flyer) < 0 || !(std::abs(s.impact_velocity) > 0)) return 0.0;
  const Body& f = s.body(s.flyer);
  double gap = std::numeric_limits<double>::max();
  for (const auto& b : s.bodies)
    if (b.name != s.flyer && b.z_min >= f.z_max) gap = std::min(gap, b.z_min - f.z_max);
  return gap == std::numeric_limits<double>::max() ? s.end_time : gap / std::abs(s.impact_velocity);
}

} // namespace

namespace {

long estimated_steps(const Scene& scene, double dt, double dt_contact) {
  const double t_meet = std::min(scene.end_time, time_to_contact(scene));
  return static_cast<long>(std::ceil(t_meet / dt + (scene.end_time - t_meet) / dt_contact - 1e-9));
}

} // namespace

long estimated_steps(const Scene& scene, const Solver& solver) {
  return estimated_steps(scene, solver.dt(), solver.dt_in_flush_contact());
}

std::vector<std::string> scene_warnings(const Scene& scene) {
  std::vector<std::string> w =
      resolution_warnings(scene, "lattice.particle_size", scene.lattice.particle_size, "particles");
  if (scene.lattice.shear_form == ShearForm::conservative)
    for (const auto& b : scene.bodies)
      if (b.elastic.nu > kConservativeShearNuLimit)
        w.push_back(fmt::format(
            "bodies.{}: card {} elastic set '{}' has nu = {:.3f}, above {:.2f}, where the "
            "conservative shear's stiffness stops being positive definite: the lattice may go "
            "unstable or soften (lattice.shear = \"paper\" has no such limit but does not keep "
            "energy)",
            b.name, b.material.file.string(), b.elastic_set, b.elastic.nu,
            kConservativeShearNuLimit));
  if (scene.lattice.shear_form == ShearForm::none)
    for (const auto& b : scene.bodies) {
      if (std::abs(b.elastic.nu - kNormalSpringPoissonRatio) < 1e-3) continue;
      ElasticSet lattice = b.elastic;
      lattice.nu = kNormalSpringPoissonRatio;
      const double m_card = constrained_modulus(b.elastic),
                   m_lattice = constrained_modulus(lattice);
      w.push_back(fmt::format(
          "bodies.{}: lattice.shear = \"none\" gives the lattice nu = {:.2f} (card {} elastic set "
          "'{}': nu = {:.3f}); with the card's E its P-wave modulus is {:+.1f} % off the card's, "
          "its longitudinal wave speed {:+.1f} %",
          b.name, kNormalSpringPoissonRatio, b.material.file.string(), b.elastic_set, b.elastic.nu,
          100 * (m_lattice / m_card - 1), 100 * (std::sqrt(m_lattice / m_card) - 1)));
    }
  return w;
}

std::vector<std::string> run_length_warnings(const Scene& scene, const Solver& solver) {
  std::vector<std::string> w;
  const double dt_contact = solver.dt_in_flush_contact(); // one O(particles) bound
  const long steps = estimated_steps(scene, solver.dt(), dt_contact);
  if (steps > kLongRunSteps)
    w.push_back(
        fmt::format("lattice: about {} steps to time.end = {:.4g} us (dt = {:.4g} ns, "
                    "{:.4g} ns once the contact is closed, contact_stiffness_factor = {:g}): "
                    "more than {}; expect a long run",
                    steps, scene.end_time * 1e6, solver.dt() * 1e9, dt_contact * 1e9,
                    scene.lattice.contact_stiffness_factor, kLongRunSteps));
  return w;
}

} // namespace sb::lattice
