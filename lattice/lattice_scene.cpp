#include "lattice/lattice_scene.hpp"

#include "lattice/relaxed_calibration.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/geometry/mesh_region.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace sb::lattice {
namespace {

// True when a body's lattice law has thresholds (every law but the elastic one).
bool any_inelastic_law(const Scene& scene) {
  for (const Body& b : scene.bodies)
    if (!b.lattice_law.empty() && b.lattice_law != "elastic") return true;
  return false;
}

} // namespace

SceneModel build_scene_model(const Scene& scene, const std::filesystem::path& cache_dir,
                             int threads, std::optional<double> z_max) {
  SceneModel m;
  const LatticeSettings& ls = scene.lattice;
  const AlphaMode alpha = ls.alpha_mode; // the case schema checked every setting's range
  m.settings.shear_form = ls.shear_form;
  m.gauge_kind = ls.gauge_kind;
  m.gauge_force = ls.gauge_force;
  m.settings.dt_safety = ls.dt_safety;
  m.settings.time_step = ls.time_step;
  m.settings.damping = ls.damping;
  m.settings.bond_viscosity = ls.bond_viscosity;
  m.settings.contact_stiffness_factor = ls.contact_stiffness_factor;
  m.settings.threads = std::max(1, threads);

  Mesh mesh = generate_mesh(scene.geometry, scene.geometry_parameters, ls.particle_size,
                            MeshKind::tetrahedral, cache_dir, ls.realization);
  if (z_max) mesh = cells_below(mesh, *z_max);
  std::vector<BodyElastic> elastic;
  // load_scene has matched the geometry's volumes and the case's bodies (case_file.cpp, with the
  // message a user gets); the lattice's mesh of the same .geo has the same volumes.
  if (!z_max && mesh.bodies.size() != scene.bodies.size())
    throw std::logic_error("lattice: the mesh's volumes are not the scene's bodies");
  for (const auto& g : mesh.bodies) {
    const int s = scene.body_index(g.name);
    if (s < 0) throw std::logic_error("lattice: mesh volume '" + g.name + "' is not a body");
    const Body& b = scene.bodies[s];
    // Without shear springs the lattice's Poisson ratio is 1/4 (Eq. 5-6 with k_s = 0): the springs
    // carry the card's E at that ratio (lattice_checks.cpp warns about the difference).
    const double nu =
        m.settings.shear_form == ShearForm::none ? kNormalSpringPoissonRatio : b.elastic.nu;
    elastic.push_back({b.name, b.material.density, b.elastic.E, nu});
    m.scene_body.push_back(s);
  }
  // The calibrations, one per Poisson ratio (neither depends on E or density), each on cubes of
  // the scene's realization of its mesher, so the same kind of lattice as the scene's.
  m.relaxation_kappa.assign(elastic.size(), 1.0);
  m.spring_factors.assign(elastic.size(), {1.0, 1.0});
  if (alpha == AlphaMode::relaxed) {
    const Mesh cube =
        calibration_cube_mesh(ls.particle_size, cache_dir, kRelaxCubeCells, ls.realization);
    std::map<double, double> kappa_of_nu;
    for (std::size_t b = 0; b < elastic.size(); ++b) {
      const auto [it, fresh] = kappa_of_nu.try_emplace(elastic[b].nu, 0.0);
      if (fresh) it->second = measure_relaxation(cube, elastic[b].nu, threads).kappa_M;
      m.relaxation_kappa[b] = it->second;
      elastic[b].E /= it->second;
    }
  }
  if (alpha == AlphaMode::matched) {
    std::map<double, ModulusMatch> match_of_nu;
    for (std::size_t b = 0; b < elastic.size(); ++b) {
      const auto [it, fresh] = match_of_nu.try_emplace(elastic[b].nu);
      if (fresh)
        it->second =
            match_card_moduli(ls.particle_size, cache_dir, ls.realization, elastic[b].nu, threads);
      m.spring_factors[b] = {it->second.kn_factor, it->second.ks_factor};
      elastic[b].kn_factor = it->second.kn_factor;
      elastic[b].ks_factor = it->second.ks_factor;
    }
  }
  m.lattice = build_lattice(mesh, elastic, alpha, &m.build, threads);
  // The springs' direction dependence, before anything reads them (fabric_correction.hpp).
  if (ls.fabric == FabricMode::axial) m.fabric = correct_axial_fabric(m.lattice);

  // Porosity in the bodies the case names (the seed's pores are in the marble), by default in
  // every body but the flyer.
  std::vector<unsigned char> porous(mesh.bodies.size(), 0);
  for (std::size_t b = 0; b < mesh.bodies.size(); ++b) {
    const auto& named = ls.porous_bodies;
    porous[b] = named.empty()
                    ? mesh.bodies[b].name != scene.flyer
                    : std::find(named.begin(), named.end(), mesh.bodies[b].name) != named.end();
    if (porous[b]) m.porous_bodies.push_back(mesh.bodies[b].name);
  }
  // (equalized thresholds on the dense lattice: threshold_equalization.hpp says why)
  if (ls.thresholds == ThresholdMode::equalized && any_inelastic_law(scene))
    m.equalization = equalize_thresholds(m.lattice, ls.shear_form, threads);
  m.porosity = remove_random_particles(m.lattice, ls.porosity, ls.seed, porous, threads);

  const double d = m.lattice.mean_bond_length();
  for (std::size_t b = 0; b < mesh.bodies.size(); ++b) {
    const Body& body = scene.bodies[m.scene_body[b]];
    const std::string law = body.lattice_law.empty() ? "elastic" : body.lattice_law;
    m.laws.push_back(law);
    m.parameters.push_back(
        resolve_law_parameters(body, law, law_reference_length(scene, d), ls.thresholds));
  }

  m.rollers = build_rollers(mesh, m.lattice, scene.roller_surfaces);
  for (const auto& g : scene.gauges)
    m.gauges.push_back({g.name, g.plane.center, g.plane.normal, g.radius});
  m.gauge_slab = d;

  // Initial velocities: the flyer at the impact velocity along +z, the others as the case says.
  const std::size_t n = m.lattice.particle_count();
  m.initial_velocity.assign(3 * n, 0.0);
  double vmax = std::abs(scene.impact_velocity);
  for (std::size_t p = 0; p < n; ++p) {
    const Body& body = scene.bodies[m.scene_body[m.lattice.particles.body[p]]];
    Vec3 v = body.initial_velocity;
    if (body.name == scene.flyer) v = {0.0, 0.0, scene.impact_velocity};
    for (int a = 0; a < 3; ++a)
      m.initial_velocity[3 * p + a] = v[a];
    vmax = std::max(vmax, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  // Instability: particle speeds far beyond anything the impact can produce (a plate impact
  // gives at most ~2x the impact velocity at a free surface).
  double c_max = 0;
  for (const auto& b : scene.bodies)
    c_max = std::max(c_max, longitudinal_wave_speed(b.elastic, b.material.density));
  m.settings.velocity_limit = std::max(20.0 * vmax, 0.1 * c_max);
  return m;
}

} // namespace sb::lattice
