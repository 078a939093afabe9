// Where the lattice's elastic moduli stand against the card (issue 12's elastic pair target):
// the `relaxed` calibration's cube (lattice/relaxed_calibration.hpp: side `cells` x d, the
// scenes' mesher and realizations, surface particles held at the affine field, the interior
// relaxed by conjugate gradients), measured by energy against the card's closed form:
//   M_a = U / (1/2 M e^2 V) for uniaxial strain e along axis a (x, y, z),
//   G_p = U / (1/2 G g^2 V) for simple shear g in plane p (xy, yz, zx),
// once for the affine field (Eq. 5-6 with the local alpha, no relaxation) and once relaxed, with
// the card's E (local alpha): measure_cube_moduli (relaxed_calibration.hpp). Then what a scene gets
// from the shipped `relaxed` mode, which divides E by kappa_M = mean over the axes of relaxed /
// affine: M_zz and the mean G of the relaxed cube over that kappa_M (the material driver's block is
// this cube, loaded along z); and the same two figures for the `matched` mode (match_card_moduli on
// this cube). Every figure is one realization; the last lines give the mean +- 95 % CI over them.
//
// usage: lattice_calibration_cube [realizations=4] [cells=10] [nu=0.2,0.33]
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/relaxed_calibration.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/analysis/ensemble.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::lattice;

namespace {

constexpr double kE = 1e10, kD = 1e-3;

std::string pct(double ratio) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.2f", 100 * (ratio - 1));
  return b;
}

std::string stat_line(const std::vector<double>& ratios) {
  std::vector<double> p;
  for (double r : ratios)
    p.push_back(100 * (r - 1));
  const EnsembleStat s = ensemble_stat(p);
  char b[64];
  std::snprintf(b, sizeof b, "%+.2f %% +- %.2f", s.mean, s.ci95);
  return b;
}

} // namespace

int main(int argc, char** argv) {
  try {
    const int realizations = argc > 1 ? std::atoi(argv[1]) : 4;
    const double cells = argc > 2 ? std::atof(argv[2]) : 10;
    std::vector<double> nus;
    std::stringstream list(argc > 3 ? argv[3] : "0.2,0.33");
    for (std::string item; std::getline(list, item, ',');) {
      char* end = nullptr;
      const double nu = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0' || !(nu > -1 && nu < 0.5))
        throw InputError("lattice_calibration_cube: Poisson ratio '" + item + "' in '" +
                         list.str() + "': expected numbers in (-1, 0.5), separated by commas");
      nus.push_back(nu);
    }
    if (realizations < 1 || !(cells >= 3) || nus.empty())
      throw InputError("usage: lattice_calibration_cube [realizations >= 1] [cells >= 3] "
                       "[nu,nu,...]");
    std::printf("calibration cube of %.0f d (d = 1 mm), energies over the card's; %% against the "
                "card\n",
                cells);
    for (const double nu : nus) {
      std::vector<double> aff_mean, aff_z, rel_mean, rel_z, g_aff, g_rel, scene_z, scene_g,
          matched_z, matched_g, matched_k, matched_diag, k_rel, diag_rel;
      for (int r = 1; r <= realizations; ++r) {
        const Mesh cube = calibration_cube_mesh(kD, default_cache_dir(), cells, r);
        const Lattice L = build_lattice(cube, {{"cube", 1000.0, kE, nu}}, AlphaMode::local);
        const CubeModuli c = measure_cube_moduli(L, kE, nu, 2);
        const double kappa = measure_relaxation(cube, nu, 2).kappa_M; // as the relaxed mode
        aff_mean.push_back(c.M_affine_mean());
        aff_z.push_back(c.M_affine[2]);
        rel_mean.push_back(c.M_relaxed_mean());
        rel_z.push_back(c.M_relaxed[2]);
        g_aff.push_back(c.G_affine_mean());
        g_rel.push_back(c.G_relaxed_mean());
        scene_z.push_back(c.M_relaxed[2] / kappa);
        scene_g.push_back(c.G_relaxed_mean() / kappa);
        const ModulusMatch match = match_card_moduli(
            cells == kMatchCubeCells
                ? cube
                : calibration_cube_mesh(kD, default_cache_dir(), kMatchCubeCells, r),
            nu, 2);
        const BodyElastic matched{"cube", 1000.0, kE, nu, match.kn_factor, match.ks_factor};
        const CubeModuli cm =
            measure_cube_moduli(build_lattice(cube, {matched}, AlphaMode::local), kE, nu, 2);
        matched_z.push_back(cm.M_relaxed[2]);
        matched_g.push_back(cm.G_relaxed_mean());
        const CubeIsotropy ci = measure_cube_isotropy(L, kE, nu, 2);
        const CubeIsotropy cmi =
            measure_cube_isotropy(build_lattice(cube, {matched}, AlphaMode::local), kE, nu, 2);
        matched_k.push_back(cmi.K_relaxed);
        matched_diag.push_back(cmi.M_diagonal_relaxed);
        k_rel.push_back(ci.K_relaxed);
        diag_rel.push_back(ci.M_diagonal_relaxed);
        std::printf(
            "nu %.2f r%d (%zu particles): M affine x/y/z %s / %s / %s %%, relaxed %s / %s "
            "/ %s %%; G affine xy/yz/zx %s / %s / %s %%, relaxed %s / %s / %s %%; "
            "kappa_M %.4f -> relaxed mode M_zz %s %%, G %s %%; matched mode (k_n x %.4f, "
            "k_s x %.4f, %d Newton steps) M_zz %s %%, G %s %%\n",
            nu, r, L.particle_count(), pct(c.M_affine[0]).c_str(), pct(c.M_affine[1]).c_str(),
            pct(c.M_affine[2]).c_str(), pct(c.M_relaxed[0]).c_str(), pct(c.M_relaxed[1]).c_str(),
            pct(c.M_relaxed[2]).c_str(), pct(c.G_affine[0]).c_str(), pct(c.G_affine[1]).c_str(),
            pct(c.G_affine[2]).c_str(), pct(c.G_relaxed[0]).c_str(), pct(c.G_relaxed[1]).c_str(),
            pct(c.G_relaxed[2]).c_str(), kappa, pct(scene_z.back()).c_str(),
            pct(scene_g.back()).c_str(), match.kn_factor, match.ks_factor, match.newton_steps,
            pct(matched_z.back()).c_str(), pct(matched_g.back()).c_str());
        std::printf("nu %.2f r%d isotropy: K affine %s %%, relaxed %s %%; M along (1,1,1) affine "
                    "%s %%, relaxed %s %%; matched mode K %s %%, M (1,1,1) %s %%\n",
                    nu, r, pct(ci.K_affine).c_str(), pct(ci.K_relaxed).c_str(),
                    pct(ci.M_diagonal_affine).c_str(), pct(ci.M_diagonal_relaxed).c_str(),
                    pct(cmi.K_relaxed).c_str(), pct(cmi.M_diagonal_relaxed).c_str());
      }
      std::printf("nu %.2f, %d realizations (mean +- 95 %% CI): M affine %s (z %s), relaxed %s "
                  "(z %s); G affine %s, relaxed %s\n",
                  nu, realizations, stat_line(aff_mean).c_str(), stat_line(aff_z).c_str(),
                  stat_line(rel_mean).c_str(), stat_line(rel_z).c_str(), stat_line(g_aff).c_str(),
                  stat_line(g_rel).c_str());
      std::printf("nu %.2f: `relaxed` mode (E / kappa_M): M_zz %s, G %s against the card\n", nu,
                  stat_line(scene_z).c_str(), stat_line(scene_g).c_str());
      std::printf("nu %.2f: `matched` mode (k_n, k_s factors): M_zz %s, G %s against the card\n",
                  nu, stat_line(matched_z).c_str(), stat_line(matched_g).c_str());
      std::printf("nu %.2f isotropy: K relaxed %s, M along (1,1,1) relaxed %s; `matched` mode: K "
                  "%s, M (1,1,1) %s against the card\n",
                  nu, stat_line(k_rel).c_str(), stat_line(diag_rel).c_str(),
                  stat_line(matched_k).c_str(), stat_line(matched_diag).c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lattice_calibration_cube: %s\n", e.what());
    return 1;
  }
}
