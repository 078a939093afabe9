#include "lattice/material_block.hpp"

#include "lattice/bonded_forces.hpp"
#include "lattice/elasticity_measure.hpp"
#include "lattice/fabric_correction.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/relaxed_calibration.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {
namespace {

constexpr double kTolerance = 1e-4;  // residual force per free particle / a bond force
constexpr int kMaxIterations = 2000; // per increment
constexpr double kMomentum = 0.9;    // heavy-ball factor of the relaxation

} // namespace

StressVoigt reaction_stress(const Lattice& L, const std::vector<unsigned char>& held,
                            const std::vector<double>& force) {
  // sigma_ab = (1/V) sum_held sym(f_ext,a X_b), f_ext = -(the bonded force on the particle).
  static const int ia[6] = {0, 1, 2, 1, 0, 0}, ib[6] = {0, 1, 2, 2, 2, 1};
  StressVoigt s{};
  double volume = 0;
  for (std::size_t p = 0; p < L.particle_count(); ++p) {
    volume += L.particles.volume[p];
    if (!held[p]) continue;
    const double* f = &force[3 * p];
    const double* x = &L.particles.position[3 * p];
    for (int I = 0; I < 6; ++I)
      s[I] -= 0.5 * (f[ia[I]] * x[ib[I]] + f[ib[I]] * x[ia[I]]);
  }
  for (double& v : s)
    v /= volume;
  return s;
}

MaterialBlock build_material_block(const Scene& scene, const Body& body,
                                   const std::filesystem::path& cache_dir, long realization,
                                   double cells, int threads) {
  const LatticeSettings& ls = scene.lattice;
  MaterialBlock b;
  b.realization = realization;
  b.shear_form = ls.shear_form;
  const AlphaMode alpha = ls.alpha_mode;
  // At the default side the relaxed mode's calibration cube is this block: the same mesh, so the
  // same kappa_M.
  const Mesh cube = calibration_cube_mesh(ls.particle_size, cache_dir, cells, realization);
  BodyElastic elastic{"cube", body.material.density, body.elastic.E, body.elastic.nu};
  if (alpha == AlphaMode::relaxed) {
    b.relaxation_kappa =
        measure_relaxation(
            cells == kRelaxCubeCells
                ? cube
                : calibration_cube_mesh(ls.particle_size, cache_dir, kRelaxCubeCells, realization),
            body.elastic.nu, threads)
            .kappa_M;
    elastic.E /= b.relaxation_kappa;
  }
  if (alpha == AlphaMode::matched) {
    // Matched on the larger cube of the same realization (kMatchCubeCells), as the scenes are.
    const ModulusMatch match =
        match_card_moduli(ls.particle_size, cache_dir, realization, body.elastic.nu, threads);
    elastic.kn_factor = match.kn_factor;
    elastic.ks_factor = match.ks_factor;
  }
  b.lattice = build_lattice(cube, {elastic}, alpha);
  // The scene's fabric setting on the block too: a calibration cube's axes differ little (affine
  // M along z over x 1.005-1.011 on 16 d and 24 d cubes, every bond), so the fit is small there.
  if (ls.fabric == FabricMode::axial) correct_axial_fabric(b.lattice);
  b.law = body.lattice_law.empty() ? "elastic" : body.lattice_law;
  if (ls.thresholds == ThresholdMode::equalized && b.law != "elastic")
    b.equalization = equalize_thresholds(b.lattice, ls.shear_form, threads);
  b.parameters = resolve_law_parameters(
      body, b.law, law_reference_length(scene, b.lattice.mean_bond_length()), ls.thresholds);
  b.interior = interior_particles(b.lattice);
  if (b.interior.empty())
    throw InputError(fmt::format("material block of body '{}': no interior particles at d = {} "
                                 "m",
                                 body.name, ls.particle_size));
  return b;
}

std::vector<MaterialSample> drive_material_block(MaterialBlock& block, StrainPathKind kind,
                                                 const StrainSchedule& schedule, int threads,
                                                 BlockDriveReport* report) {
  const Lattice& L = block.lattice;
  const std::size_t n = L.particle_count(), nb = L.bond_count();
  const std::vector<unsigned char>& held = L.particles.on_surface;
  const std::array<double, 9> G0 = path_gradient(kind);

  // Elastic relaxed field of the unit gradient: W = (relaxed - affine) per unit path strain.
  constexpr double kProbe = 1e-4;
  std::vector<double> fluctuation = affine_displacements(L, G0, kProbe);
  {
    ElasticOperator K(L, block.shear_form, threads);
    const RelaxationResult r = relax_free_particles(K, held, fluctuation, 1e-9, 5000);
    if (!r.converged)
      throw RunError(fmt::format("material block: the elastic relaxation did not converge ({} "
                                 "iterations, residual {:.2e})",
                                 r.iterations, r.residual));
    const std::vector<double> affine = affine_displacements(L, G0, kProbe);
    for (std::size_t i = 0; i < 3 * n; ++i)
      fluctuation[i] = (fluctuation[i] - affine[i]) / kProbe;
  }

  auto groups = make_bond_groups(L, {block.law}, {block.parameters});
  std::vector<BondGroup*> group_ptrs;
  for (auto& g : groups)
    group_ptrs.push_back(g.get());

  // Relaxation scale per particle: a bound of its stiffness row (springs at both ends, the
  // normal ones at the law's largest tangent: the Hugoniot stiffening's is several times k_n).
  std::vector<double> stiffness(n, 0.0);
  double kn_sum = 0;
  for (const BondGroup* g : group_ptrs) {
    const double tangent = g->tangent_ratio();
    for (std::size_t b = g->begin(); b < g->end(); ++b) {
      const double k = tangent * std::abs(L.bonds.kn[b]) + 3.0 * std::abs(L.bonds.ks[b]);
      stiffness[L.bonds.i[b]] += 2.0 * k;
      stiffness[L.bonds.j[b]] += 2.0 * k;
      kn_sum += L.bonds.kn[b];
    }
  }
  const double bond_force_scale = kn_sum / nb * L.mean_bond_length();
  double peak = 0;
  for (double e : schedule.strain)
    peak = std::max(peak, e);
  BondedWork work(L, block.shear_form);
  std::vector<double> u(3 * n), force(3 * n), velocity(3 * n, 0.0), correction(3 * n, 0.0);
  std::vector<unsigned char> is_interior(n, 0);
  for (int p : block.interior)
    is_interior[p] = 1;

  BlockDriveReport rep;
  std::vector<MaterialSample> out;
  for (std::size_t k = 0; k < schedule.time.size(); ++k) {
    const double e = schedule.strain[k];
    const std::vector<double> affine = affine_displacements(L, G0, e);
    for (std::size_t i = 0; i < 3 * n; ++i)
      u[i] = held[i / 3] ? affine[i] : affine[i] + e * fluctuation[i] + correction[i];
    std::fill(velocity.begin(), velocity.end(), 0.0);
    // A bond force of this increment (at least 1e-3 of the peak's, so e = 0 converges).
    const double tolerance = kTolerance * bond_force_scale * std::max(e, 1e-3 * peak);
    BondSweepInput in;
    in.time = schedule.time[k];
    in.threads = threads;
    int it = 0;
    double residual = 0;
    for (;; ++it) {
      in.u = u.data();
      in.dt = it == 0 && k > 0 ? schedule.time[k] - schedule.time[k - 1] : 0.0;
      bonded_forces(L, block.shear_form, group_ptrs, in, work, force.data());
      residual = 0;
      for (std::size_t p = 0; p < n; ++p)
        if (!held[p])
          residual = std::max(residual, std::sqrt(force[3 * p] * force[3 * p] +
                                                  force[3 * p + 1] * force[3 * p + 1] +
                                                  force[3 * p + 2] * force[3 * p + 2]));
      if (residual <= tolerance || it == kMaxIterations) break;
      for (std::size_t i = 0; i < 3 * n; ++i) {
        if (held[i / 3]) continue;
        velocity[i] = kMomentum * velocity[i] + force[i] / stiffness[i / 3];
        u[i] += velocity[i];
      }
    }
    rep.total_iterations += it;
    rep.max_iterations = std::max(rep.max_iterations, it);
    if (residual > tolerance) {
      ++rep.unconverged;
      rep.worst_residual = std::max(rep.worst_residual, residual / tolerance);
    }
    for (std::size_t i = 0; i < 3 * n; ++i)
      correction[i] = held[i / 3] ? 0.0 : u[i] - affine[i] - e * fluctuation[i];

    MaterialSample s;
    s.time = schedule.time[k];
    s.strain = e;
    s.stress = reaction_stress(L, held, force);
    double damage = 0;
    std::size_t counted = 0;
    for (const BondGroup* g : group_ptrs)
      for (std::size_t b = g->begin(); b < g->end(); ++b)
        if (is_interior[L.bonds.i[b]] || is_interior[L.bonds.j[b]]) {
          damage += g->damage(b - g->begin());
          ++counted;
        }
    s.damage = counted ? damage / counted : 0.0;
    for (double v : s.stress)
      if (!std::isfinite(v))
        throw RunError(fmt::format("material block ({}): non-finite stress at path strain {:.4g}",
                                   block.law, e));
    out.push_back(s);
  }
  if (report) *report = rep;
  return out;
}

} // namespace sb::lattice
