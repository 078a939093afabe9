#include "lattice_test_support.hpp"

#include "lattice/elastic_operator.hpp"

#include "workbench/geometry/geometry.hpp"

#include <cmath>
#include <random>

namespace sb::lattice::test {

std::filesystem::path source_dir() {
  return SB_SOURCE_DIR;
}

Mesh box_mesh(double lx, double ly, double lz, double h) {
  return generate_mesh(source_dir() / "tests/lattice/data/box.geo",
                       {{"lx", lx}, {"ly", ly}, {"lz", lz}}, h * 1e-3, MeshKind::tetrahedral, {});
}

Mesh two_box_mesh(double side_a, double side_b, double h, const Vec3& shift) {
  Mesh a = box_mesh(side_a, side_a, side_a, h);
  const Mesh b = box_mesh(side_b, side_b, side_b, h);
  const int offset = static_cast<int>(a.nodes.size());
  for (Vec3 x : b.nodes) {
    for (int k = 0; k < 3; ++k)
      x[k] += shift[k] * 1e-3;
    a.nodes.push_back(x);
  }
  for (int v : b.cells)
    a.cells.push_back(v + offset);
  for (std::size_t c = 0; c < b.n_cells(); ++c)
    a.cell_body.push_back(1);
  a.bodies[0].name = "a";
  a.bodies.push_back(b.bodies[0]);
  a.bodies[1].name = "b";
  a.faces.clear();
  a.face_surface.clear();
  a.surfaces.clear();
  a.planes.clear();
  return a;
}

Lattice box_lattice(double lx, double ly, double lz, double h, double E, double nu, double density,
                    AlphaMode alpha) {
  const Mesh mesh = box_mesh(lx, ly, lz, h);
  return build_lattice(mesh, {{"block", density, E, nu}}, alpha);
}

std::vector<double> random_velocities(std::size_t particles, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> v(3 * particles);
  for (double& x : v)
    x = U(rng);
  return v;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, std::abs(a[k] - b[k]));
    m = std::max(m, std::abs(b[k]));
  }
  return d / m;
}

Eigen::MatrixXd assembled_stiffness(const Lattice& L, ShearForm form) {
  ElasticOperator op(L, form);
  const int m = static_cast<int>(op.size());
  Eigen::MatrixXd K(m, m);
  std::vector<double> u(m, 0.0), f(m);
  for (int j = 0; j < m; ++j) {
    u[j] = 1.0;
    op.apply(u.data(), f.data());
    for (int i = 0; i < m; ++i)
      K(i, j) = -f[i];
    u[j] = 0.0;
  }
  return K;
}

double dense_omega_max(const Lattice& L, ShearForm form) {
  const Eigen::MatrixXd K = assembled_stiffness(L, form);
  Eigen::VectorXd s(K.rows());
  for (int i = 0; i < K.rows(); ++i)
    s(i) = 1.0 / std::sqrt(L.particles.mass[i / 3]);
  const Eigen::MatrixXd A = s.asDiagonal() * K * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (A + A.transpose()),
                                                     Eigen::EigenvaluesOnly);
  return std::sqrt(eig.eigenvalues().maxCoeff());
}

CollidingBlocks colliding_blocks(double gap_mm, double v0) {
  const Mesh mesh = two_box_mesh(4, 4, 1.0, {0, 0, 4 + gap_mm});
  CollidingBlocks c{
      build_lattice(mesh, {{"a", 2680, 40e9, 0.2}, {"b", 2680, 40e9, 0.2}}, AlphaMode::local), {}};
  const std::size_t n = c.lattice.particle_count();
  c.velocity.assign(3 * n, 0.0);
  for (std::size_t p = 0; p < n; ++p)
    if (c.lattice.particles.body[p] == 0) c.velocity[3 * p + 2] = v0;
  return c;
}

} // namespace sb::lattice::test
