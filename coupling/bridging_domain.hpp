// The bridging-domain coupling of a lattice and a continuum (Xiao & Belytschko 2004): across an
// overlap the two models share the energy by a linear weight, and the lattice particles in the
// overlap are tied to the continuum's interpolated velocity by Lagrange multipliers.
//
// The weighted Hamiltonian
//   H = sum_L beta (kinetic + bond energy) + sum_C alpha (kinetic + cell energy)
//       + sum_i lambda_i . (u_i - sum_I N_I(x_i) u_I),        alpha + beta = 1,
// with alpha the continuum's weight (0 at the lattice end of the overlap, 1 at the continuum end),
// gives per step (central differences, lumped masses M scaled by the weights):
//   1. each side's trial velocities from its own weighted forces;
//   2. the constraint g = G_L v_L - G_C v_C = 0 on the overlap particles (G_L picks the particle,
//      G_C interpolates the continuum with its shape functions): with
//      A = G_L M_L^-1 G_L^T + G_C M_C^-1 G_C^T (constant, factorised once)
//      solve A mu = g(v*) and correct v_L -= M_L^-1 G_L^T mu, v_C += M_C^-1 G_C^T mu.
// The correction is the projection of the trial velocities onto the constraint in the
// kinetic-energy metric. Both half-step velocities satisfy the constraint, so the multipliers'
// forces do no work over a step: the scheme keeps the leapfrog's energy exactly (coupled_bar.hpp
// measures it), and the short waves the continuum cannot carry are reflected into the lattice,
// not absorbed.
//
// This file is the method-agnostic part: the weight, the constraint and its solve, over plain
// arrays of `components` values per point (1 for a bar, 3 for a body).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cstddef>
#include <vector>

namespace sb::coupling {

/// The continuum's energy weight along the coupling axis: 0 where
/// only the lattice lives (z <= z_begin), 1 where only the continuum does (z >= z_end), linear in
/// between. The lattice's weight is 1 - alpha.
struct OverlapWeight {
  double z_begin = 0; // m: the overlap's lattice-side end
  double z_end = 0;   // m: its continuum-side end
  double continuum(double z) const;
  double lattice(double z) const { return 1.0 - continuum(z); }
  bool inside(double z) const { return z >= z_begin && z <= z_end; }
};

/// One overlap particle's tie to the continuum: u_particle = sum_k weight_k u_node_k.
struct Tie {
  std::size_t particle = 0;
  std::vector<std::size_t> nodes;
  std::vector<double> weights; // the continuum shape functions at the particle, summing to 1
};

class BridgingConstraint {
public:
  /// `lattice_mass` and `continuum_mass`: the weighted lumped masses (per point, every component
  /// the same), all positive for the points a tie names. Throws std::invalid_argument otherwise.
  BridgingConstraint(std::vector<Tie> ties, const std::vector<double>& lattice_mass,
                     const std::vector<double>& continuum_mass, int components);

  /// Projects the trial velocities (components per point, interleaved) onto g = 0.
  void correct(std::vector<double>& lattice_velocity,
               std::vector<double>& continuum_velocity) const;

  /// max over ties and components of |g| for the given velocities (or displacements).
  double mismatch(const std::vector<double>& lattice_values,
                  const std::vector<double>& continuum_values) const;

  std::size_t size() const { return ties_.size(); }
  const std::vector<Tie>& ties() const { return ties_; }

private:
  std::vector<Tie> ties_;
  std::vector<double> inv_mass_lattice_, inv_mass_continuum_;
  int components_ = 1;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

} // namespace sb::coupling
