// Why a lattice yields earlier than the continuum's spring bundle on the same card (issue 12's
// hydrostatic and shear-break pairs): under a homogeneous strain every spring of the bundle has
// the affine strain of its direction, while the bonds of a random lattice in equilibrium spread
// around it. This bench measures that spread on the calibration cube (side `cells` x d, the
// scenes' mesher and realizations, surface held at the affine field, interior relaxed by
// conjugate gradients, every spring elastic, local alpha) for hydrostatic strain e in each axis:
// per bond of two interior particles the normal strain over the affine one,
//   r = (delta / l) / e   (1 for every spring of the bundle),
// and its mean, standard deviation and quantiles. A hydro spring yields when its compression
// reaches u_c1: with lattice.thresholds = "strain" (u_c1 l / l_mean) at r e = u_c1 / l_mean, so
// a bond of ratio r yields at 1 / r of the bundle's strain; with the seed's displacement
// thresholds at r e l / l_mean = u_c1 / l_mean, which the ratio q = r l / l_mean measures. The
// fraction of bonds with r (or q) above 1.25 and 1.5 is the fraction that has yielded at 0.8 and
// 0.67 of the bundle's yield strain. Every realization is printed; the last line gives the mean
// +- 95 % CI over them.
//
// usage: lattice_bond_strain_spread [realizations=4] [cells=10] [nu=0.2]
#include "lattice/bond_kinematics.hpp"
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/relaxed_calibration.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/analysis/ensemble.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::lattice;

namespace {

constexpr double kE = 1e10, kD = 1e-3, kStrain = 1e-4;

struct Spread {
  double mean = 0, sd = 0, p01 = 0, p99 = 0, above125 = 0, above150 = 0;
};

Spread spread_of(std::vector<double> x) {
  if (x.size() < 2)
    throw InputError("lattice_bond_strain_spread: fewer than two interior bonds (a larger cube?)");
  Spread s;
  for (double v : x)
    s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x)
    s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(x.size() - 1));
  std::sort(x.begin(), x.end());
  const auto at = [&](double q) { return x[static_cast<std::size_t>(q * (x.size() - 1))]; };
  s.p01 = at(0.01);
  s.p99 = at(0.99);
  for (double v : x) {
    s.above125 += v > 1.25 ? 1.0 : 0.0;
    s.above150 += v > 1.5 ? 1.0 : 0.0;
  }
  s.above125 /= static_cast<double>(x.size());
  s.above150 /= static_cast<double>(x.size());
  return s;
}

// Mean +- 95 % CI of the realizations' figures, times `scale` (both scale linearly).
std::string ci(const std::vector<double>& v, double scale) {
  const EnsembleStat e = ensemble_stat(v);
  return fmt::format("{:.3g} +- {:.2g}", scale * e.mean, scale * e.ci95);
}

} // namespace

int main(int argc, char** argv) {
  try {
    const int realizations = argc > 1 ? std::atoi(argv[1]) : 4;
    const double cells = argc > 2 ? std::atof(argv[2]) : 10;
    const double nu = argc > 3 ? std::atof(argv[3]) : 0.2;
    if (realizations < 1 || !(cells >= 6) || !(nu > -1 && nu < 0.4))
      throw InputError("usage: lattice_bond_strain_spread [realizations >= 1] [cells >= 6] "
                       "[nu in (-1, 0.4)]");
    std::printf("hydrostatic strain on the %.0f d calibration cube (d = 1 mm, nu %.2f), relaxed "
                "elastic: r = bond strain / affine strain, q = r l / l_mean\n",
                cells, nu);
    std::vector<double> sd_r, p99_r, a125_r, a150_r, sd_q, p99_q, a125_q, a150_q;
    for (int real = 1; real <= realizations; ++real) {
      const Mesh cube = calibration_cube_mesh(kD, default_cache_dir(), cells, real);
      const Lattice L = build_lattice(cube, {{"cube", 1000.0, kE, nu}}, AlphaMode::local);
      const std::size_t n = L.particle_count();
      std::vector<double> u(3 * n);
      for (std::size_t k = 0; k < 3 * n; ++k)
        u[k] = kStrain * L.particles.position[k];
      ElasticOperator K(L, ShearForm::conservative, 2);
      const RelaxationResult res = relax_free_particles(K, L.particles.on_surface, u, 1e-9, 5000);
      if (!res.converged)
        throw RunError("lattice_bond_strain_spread: the cube did not reach equilibrium");
      const double l_mean = L.mean_bond_length();
      std::vector<double> r, q;
      const Bonds& B = L.bonds;
      for (std::size_t b = 0; b < L.bond_count(); ++b) {
        const int i = B.i[b], j = B.j[b];
        if (L.particles.on_surface[i] || L.particles.on_surface[j]) continue;
        r.push_back(normal_deformation(u.data(), i, j, B.normal(b)) / B.length(b) / kStrain);
        q.push_back(r.back() * B.length(b) / l_mean);
      }
      const Spread sr = spread_of(r), sq = spread_of(q);
      std::printf("r%d (%zu interior bonds, CG %d iterations): r mean %.4f sd %.3f, 1 %% / 99 %% "
                  "%.3f / %.3f, above 1.25 / 1.5: %.2f / %.2f %%; q mean %.4f sd %.3f, 1 %% / "
                  "99 %% %.3f / %.3f, above 1.25 / 1.5: %.2f / %.2f %%\n",
                  real, r.size(), res.iterations, sr.mean, sr.sd, sr.p01, sr.p99, 100 * sr.above125,
                  100 * sr.above150, sq.mean, sq.sd, sq.p01, sq.p99, 100 * sq.above125,
                  100 * sq.above150);
      sd_r.push_back(sr.sd);
      p99_r.push_back(sr.p99);
      a125_r.push_back(sr.above125);
      a150_r.push_back(sr.above150);
      sd_q.push_back(sq.sd);
      p99_q.push_back(sq.p99);
      a125_q.push_back(sq.above125);
      a150_q.push_back(sq.above150);
    }
    std::printf("%d realizations (mean +- 95 %% CI): strain thresholds (r): sd %s, 99 %% %s, "
                "above 1.25 %s %%, above 1.5 %s %%; displacement thresholds (q): sd %s, 99 %% "
                "%s, above 1.25 %s %%, above 1.5 %s %%\n",
                realizations, ci(sd_r, 1).c_str(), ci(p99_r, 1).c_str(), ci(a125_r, 100).c_str(),
                ci(a150_r, 100).c_str(), ci(sd_q, 1).c_str(), ci(p99_q, 1).c_str(),
                ci(a125_q, 100).c_str(), ci(a150_q, 100).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lattice_bond_strain_spread: %s\n", e.what());
    return 1;
  }
}
