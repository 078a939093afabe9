#include "lattice/threshold_equalization.hpp"

#include "lattice/bond_kinematics.hpp"
#include "lattice/elastic_operator.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/base/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <vector>

namespace sb::lattice {

EqualizationReport equalize_thresholds(Lattice& L, ShearForm form, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = L.particle_count(), nb = L.bond_count();
  Bonds& B = L.bonds;
  // Held: the free surfaces and every particle bonded to another body (a hydrostatic strain is
  // not an equilibrium across an interface of two materials: the concentration there is the
  // continuum's too, not the lattice's to remove).
  std::vector<unsigned char> held = L.particles.on_surface;
  held.resize(n, 0);
  for (std::size_t b = 0; b < nb; ++b)
    if (L.particles.body[B.i[b]] != L.particles.body[B.j[b]]) held[B.i[b]] = held[B.j[b]] = 1;
  // The relaxation is linear: any small strain gives the same ratios.
  constexpr double kStrain = 1e-4;
  std::vector<double> u(3 * n);
  for (std::size_t k = 0; k < 3 * n; ++k)
    u[k] = kStrain * L.particles.position[k];
  ElasticOperator K(L, form == ShearForm::none ? ShearForm::none : ShearForm::conservative,
                    threads);
  // 1e-7 of the initial residual: the ratios to ~1e-4 (the relaxation's displacement error
  // against the bond's own deformation).
  const RelaxationResult res = relax_free_particles(K, held, u, 1e-7, 20000);
  if (!res.converged)
    throw RunError(fmt::format("lattice.thresholds = \"equalized\": the hydrostatic relaxation "
                               "did not converge ({} iterations, residual {:.2e})",
                               res.iterations, res.residual));
  EqualizationReport rep;
  rep.iterations = res.iterations;
  rep.bonds = nb;
  B.threshold_factor.resize(nb);
  double sum = 0, sum2 = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const double r =
        normal_deformation(u.data(), B.i[b], B.j[b], B.normal(b)) / (kStrain * B.length(b));
    sum += r;
    sum2 += r * r;
    rep.min = b == 0 ? r : std::min(rep.min, r);
    rep.max = b == 0 ? r : std::max(rep.max, r);
    const bool measured = r >= kMinFactor && r <= kMaxFactor;
    if (!measured) ++rep.unequalized;
    B.threshold_factor[b] = static_cast<float>(measured ? r : 1.0);
  }
  if (nb > 1) {
    rep.mean = sum / static_cast<double>(nb);
    rep.sd = std::sqrt(std::max(0.0, (sum2 - sum * rep.mean) / static_cast<double>(nb - 1)));
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rep;
}

} // namespace sb::lattice
