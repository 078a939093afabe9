#include "lattice/relaxed_calibration.hpp"

#include "lattice/elastic_operator.hpp"
#include "lattice/elasticity_measure.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/output/atomic_file.hpp"
#include "workbench/physics/hugoniot_stiffening.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>

namespace sb::lattice {
namespace {

// Same meshing options as meshes/*.geo (Delaunay tetrahedra of size h).
constexpr const char* kCubeGeo =
    R"(// Calibration cube of the lattice's "relaxed" alpha mode (lattice/relaxed_calibration.cpp).
DefineConstant[
  side = {10, Name "Parameters/side"},
  h = {1, Name "Parameters/h"},
  kind = {0, Name "Parameters/kind"}
];
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFactor = 1;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeFromPoints = 1;
Mesh.MeshSizeExtendFromBoundary = 1;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.RecombineAll = 0;
Mesh.SubdivisionAlgorithm = 0;
Point(1) = {0, 0, 0, h};
Point(2) = {side, 0, 0, h};
Point(3) = {side, side, 0, h};
Point(4) = {0, side, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
out[] = Extrude {0, 0, side} { Surface{1}; };
Physical Volume("cube") = {out[1]};
)";

} // namespace

Mesh calibration_cube_mesh(double d, const std::filesystem::path& cache_dir, double cells,
                           long realization) {
  const std::filesystem::path dir =
      cache_dir.empty() ? std::filesystem::temp_directory_path() : cache_dir;
  std::filesystem::create_directories(dir);
  const auto geo = dir / "lattice_calibration_cube.geo";
  {
    std::ifstream in(geo);
    const std::string have((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (have != kCubeGeo) write_file_atomically(geo, std::string(kCubeGeo));
  }
  return generate_mesh(geo, {{"side", cells * d * 1e3}}, d, MeshKind::tetrahedral, cache_dir,
                       realization);
}

namespace {

// The six affine fields of the calibrations: uniaxial strain e along axis a (a = 0, 1, 2) and
// simple shear u_a = e X_(a+1) (a = 3, 4, 5 for the planes xy, yz, zx).
std::vector<double> affine_field(const Lattice& L, int k, double e) {
  const std::size_t n = L.particle_count();
  const int a = k % 3, j = k < 3 ? a : (a + 1) % 3;
  std::vector<double> u(3 * n, 0.0);
  for (std::size_t p = 0; p < n; ++p)
    u[3 * p + a] = e * L.particles.position[3 * p + j];
  return u;
}

double bounding_box_volume(const Lattice& L) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], L.particles.position[3 * p + a]);
      hi[a] = std::max(hi[a], L.particles.position[3 * p + a]);
    }
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

// The card's energies of the two paths at strain e over the cube's volume V: uniaxial strain,
// simple shear.
std::array<double, 2> card_energies(double E, double nu, double e, double V) {
  const LameConstants l = LameConstants::from_young(E, nu);
  return {0.5 * (l.lambda + 2 * l.mu) * e * e * V, 0.5 * l.mu * e * e * V};
}

Lattice with_factors(const Lattice& base, double fn, double fs) {
  Lattice L = base;
  for (BondScalar& k : L.bonds.kn)
    k *= fn;
  for (BondScalar& k : L.bonds.ks)
    k *= fs;
  return L;
}

} // namespace

RelaxationCalibration measure_relaxation(const Mesh& cube, double nu, int threads) {
  // E and density only scale energies; the ratio depends on the geometry and nu alone.
  const Lattice L = build_lattice(cube, {{"cube", 1000.0, 1e10, nu}}, AlphaMode::local);
  RelaxationCalibration c;
  c.particles = L.particle_count();
  ElasticOperator K(L, ShearForm::conservative, threads);
  double lo = 1e300, hi = -1e300, sum = 0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> u = affine_field(L, axis, 1e-4);
    const double affine = elastic_energy(K, u);
    const RelaxationResult r = relax_free_particles(K, L.particles.on_surface, u, 1e-7, 3000);
    if (!r.converged)
      throw RunError(fmt::format("lattice relaxed alpha: the calibration cube (nu = {}) did not "
                                 "reach equilibrium ({} iterations, residual {:.2e}); its "
                                 "stiffness may be indefinite (nu too close to 0.4)",
                                 nu, r.iterations, r.residual));
    c.cg_iterations += r.iterations;
    const double kappa = r.energy / affine;
    lo = std::min(lo, kappa);
    hi = std::max(hi, kappa);
    sum += kappa;
  }
  c.kappa_M = sum / 3;
  c.spread = hi - lo;
  return c;
}

CubeModuli measure_cube_moduli(const Lattice& L, double E, double nu, int threads) {
  const double e = 1e-4;
  const std::array<double, 2> card = card_energies(E, nu, e, bounding_box_volume(L));
  ElasticOperator K(L, ShearForm::conservative, threads);
  CubeModuli c;
  for (int k = 0; k < 6; ++k) {
    std::vector<double> u = affine_field(L, k, e);
    const int path = k < 3 ? 0 : 1;
    const double affine = elastic_energy(K, u) / card[path];
    const RelaxationResult r = relax_free_particles(K, L.particles.on_surface, u, 1e-9, 3000);
    if (!r.converged)
      throw RunError(fmt::format("lattice: a cube's relaxation (nu = {}) did not converge ({} "
                                 "iterations, residual {:.2e})",
                                 nu, r.iterations, r.residual));
    (path == 0 ? c.M_affine : c.G_affine)[k % 3] = affine;
    (path == 0 ? c.M_relaxed : c.G_relaxed)[k % 3] = r.energy / card[path];
  }
  return c;
}

CubeIsotropy measure_cube_isotropy(const Lattice& L, double E, double nu, int threads) {
  const double e = 1e-4, third = e / 3;
  const LameConstants lame = LameConstants::from_young(E, nu);
  const double V = bounding_box_volume(L), bulk = lame.lambda + 2.0 / 3.0 * lame.mu;
  ElasticOperator K(L, ShearForm::conservative, threads);
  const auto measure = [&](const std::array<double, 9>& grad, double card_energy, double& affine,
                           double& relaxed) {
    std::vector<double> u = affine_displacements(L, grad);
    affine = elastic_energy(K, u) / card_energy;
    const RelaxationResult r = relax_free_particles(K, L.particles.on_surface, u, 1e-9, 3000);
    if (!r.converged)
      throw RunError(fmt::format("lattice: a cube's relaxation (nu = {}) did not converge ({} "
                                 "iterations, residual {:.2e})",
                                 nu, r.iterations, r.residual));
    relaxed = r.energy / card_energy;
  };
  CubeIsotropy c;
  measure({e, 0, 0, 0, e, 0, 0, 0, e}, 4.5 * bulk * e * e * V, c.K_affine, c.K_relaxed);
  // u = e (n . x) n along n = (1, 1, 1) / sqrt 3: grad u = e n (x) n.
  measure({third, third, third, third, third, third, third, third, third},
          card_energies(E, nu, e, V)[0], c.M_diagonal_affine, c.M_diagonal_relaxed);
  return c;
}

ModulusMatch match_card_moduli(const Mesh& cube, double nu, int threads) {
  const double E = 1e10, e = 1e-4; // E only scales energies
  const Lattice base = build_lattice(cube, {{"cube", 1000.0, E, nu}}, AlphaMode::local);
  const Lattice normal_only = with_factors(base, 1.0, 0.0),
                shear_only = with_factors(base, 0.0, 1.0);
  ElasticOperator Kn(normal_only, ShearForm::conservative, threads);
  ElasticOperator Ks(shear_only, ShearForm::conservative, threads);
  const std::array<double, 2> target = card_energies(E, nu, e, bounding_box_volume(base));
  const bool shear_springs = nu != 0.25; // Eq. 6: k_s = 0 at nu = 1/4
  ModulusMatch m;
  m.particles = base.particle_count();
  std::vector<std::vector<double>> fields;
  for (int k = 0; k < 6; ++k)
    fields.push_back(affine_field(base, k, e));
  double fn = 1.0, fs = 1.0;
  for (int step = 0; step < 8; ++step) {
    const Lattice L = with_factors(base, fn, fs);
    ElasticOperator K(L, ShearForm::conservative, threads);
    // Mean energies of the two paths, total and per unit factor of each spring family.
    double U[2] = {0, 0}, Un[2] = {0, 0}, Us[2] = {0, 0};
    for (int k = 0; k < 6; ++k) {
      const RelaxationResult r =
          relax_free_particles(K, L.particles.on_surface, fields[k], 1e-8, 3000);
      if (!r.converged)
        throw RunError(fmt::format("lattice matched alpha: the calibration cube (nu = {}) did "
                                   "not reach equilibrium ({} iterations, residual {:.2e})",
                                   nu, r.iterations, r.residual));
      const int path = k < 3 ? 0 : 1;
      U[path] += r.energy / 3;
      Un[path] += elastic_energy(Kn, fields[k]) / 3;
      Us[path] += elastic_energy(Ks, fields[k]) / 3;
    }
    m.M_error = U[0] / target[0] - 1;
    m.G_error = U[1] / target[1] - 1;
    m.kn_factor = fn;
    m.ks_factor = fs;
    m.newton_steps = step;
    const bool done = std::abs(m.M_error) < 1e-4 && (!shear_springs || std::abs(m.G_error) < 1e-4);
    if (done) return m;
    if (!shear_springs) {
      fn = target[0] / Un[0]; // U_M = f_n U_n exactly when there is no shear spring
    } else {
      const double det = Un[0] * Us[1] - Us[0] * Un[1];
      fn = (target[0] * Us[1] - Us[0] * target[1]) / det;
      fs = (Un[0] * target[1] - target[0] * Un[1]) / det;
    }
    if (!(fn > 0.5 && fn < 2.0 && fs > 0.5 && fs < 2.0))
      throw RunError(fmt::format("lattice matched alpha: the calibration cube (nu = {}) asks for "
                                 "spring factors k_n x {:.3g}, k_s x {:.3g}, outside (0.5, 2): "
                                 "use lattice.alpha = \"relaxed\"",
                                 nu, fn, fs));
  }
  throw RunError(fmt::format("lattice matched alpha: the calibration cube (nu = {}) did not match "
                             "the card in 8 Newton steps (M {:+.2e}, G {:+.2e})",
                             nu, m.M_error, m.G_error));
}

ModulusMatch match_card_moduli(double d, const std::filesystem::path& cache_dir, long realization,
                               double nu, int threads) {
  return match_card_moduli(calibration_cube_mesh(d, cache_dir, kMatchCubeCells, realization), nu,
                           threads);
}

} // namespace sb::lattice
