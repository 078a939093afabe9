#include "lattice/relaxed_calibration.hpp"

#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/output/atomic_file.hpp"

#include <algorithm>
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

RelaxationCalibration measure_relaxation(const Mesh& cube, double nu, int threads) {
  // E and density only scale energies; the ratio depends on the geometry and nu alone.
  const Lattice L = build_lattice(cube, {{"cube", 1000.0, 1e10, nu}}, AlphaMode::local);
  RelaxationCalibration c;
  c.particles = L.particle_count();
  ElasticOperator K(L, ShearForm::conservative, threads);
  const std::size_t n = L.particle_count();
  double lo = 1e300, hi = -1e300, sum = 0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> u(3 * n, 0.0);
    for (std::size_t p = 0; p < n; ++p)
      u[3 * p + axis] = 1e-4 * L.particles.position[3 * p + axis];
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

} // namespace sb::lattice
