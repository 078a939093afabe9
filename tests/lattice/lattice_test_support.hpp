// Shared helpers of the lattice tests: small gmsh tet meshes and lattices built from them.
#pragma once

#include "lattice/force_gather.hpp"
#include "lattice/lattice.hpp"
#include "lattice/lattice_build.hpp"
#include "workbench/geometry/mesh.hpp"

#include <Eigen/Dense>
#include <filesystem>
#include <vector>

namespace sb::lattice::test {

/// The repository's source folder (for meshes/, cases/, tests/lattice/data/).
std::filesystem::path source_dir();

/// A box [0, lx] x [0, ly] x [0, lz] (mm) meshed with tets of size h (mm); one body "block".
Mesh box_mesh(double lx_mm, double ly_mm, double lz_mm, double h_mm);

/// Two box meshes as one mesh with bodies "a" and "b"; b is shifted by (dx, dy, dz) mm.
Mesh two_box_mesh(double side_a_mm, double side_b_mm, double h_mm, const Vec3& shift_b_mm);

/// The lattice of box_mesh for one material.
Lattice box_lattice(double lx_mm, double ly_mm, double lz_mm, double h_mm, double E, double nu,
                    double density, AlphaMode alpha = AlphaMode::local);

/// 3 velocity components per particle, each uniform in (-1, 1) m/s from mt19937_64(seed): the
/// random start of the energy and stability runs.
std::vector<double> random_velocities(std::size_t particles, unsigned seed);

/// max_k |a_k - b_k| / max_k |b_k|: how far a run is from a reference run, relative to its largest
/// value.
double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b);

/// K assembled column by column from the time loop's own force routine (ElasticOperator; f = -K u
/// is linear, so K e_j = -f(e_j) exactly), not symmetrised.
Eigen::MatrixXd assembled_stiffness(const Lattice& lattice,
                                    ShearForm form = ShearForm::conservative);

/// omega_max of the lattice, rad/s: the square root of the largest eigenvalue of M^-1/2 K M^-1/2
/// with K assembled as above (symmetrised).
double dense_omega_max(const Lattice& lattice, ShearForm form = ShearForm::conservative);

/// Two 4 mm blocks of 1 mm tets (bodies "a" and "b", E 40 GPa, nu 0.2, 2680 kg/m^3), b above a
/// by a gap of `gap_mm`, and the velocities that send a at b along z at v0 m/s (b at rest).
struct CollidingBlocks {
  Lattice lattice;
  std::vector<double> velocity;
};
CollidingBlocks colliding_blocks(double gap_mm, double v0);

} // namespace sb::lattice::test
