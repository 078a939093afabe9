#include "coupling/bridging_domain.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace sb::coupling {

double OverlapWeight::continuum(double z) const {
  if (z <= z_begin) return 0.0;
  if (z >= z_end) return 1.0;
  return (z - z_begin) / (z_end - z_begin);
}

BridgingConstraint::BridgingConstraint(std::vector<Tie> ties, const std::vector<double>& m_L,
                                       const std::vector<double>& m_C, int components)
    : ties_(std::move(ties)), components_(components) {
  if (components_ < 1) throw std::invalid_argument("BridgingConstraint: components < 1");
  inv_mass_lattice_.resize(m_L.size());
  inv_mass_continuum_.resize(m_C.size());
  for (std::size_t i = 0; i < m_L.size(); ++i)
    inv_mass_lattice_[i] = m_L[i] > 0 ? 1.0 / m_L[i] : 0.0;
  for (std::size_t i = 0; i < m_C.size(); ++i)
    inv_mass_continuum_[i] = m_C[i] > 0 ? 1.0 / m_C[i] : 0.0;

  // A = G_L M_L^-1 G_L^T + G_C M_C^-1 G_C^T: the lattice part is diagonal; two ties couple
  // through every continuum node they share.
  std::map<std::size_t, std::vector<std::pair<std::size_t, double>>> ties_at_node;
  for (std::size_t t = 0; t < ties_.size(); ++t) {
    const Tie& tie = ties_[t];
    if (tie.particle >= m_L.size() || !(m_L[tie.particle] > 0))
      throw std::invalid_argument("BridgingConstraint: tie " + std::to_string(t) +
                                  " names a particle without positive weighted mass");
    if (tie.nodes.size() != tie.weights.size())
      throw std::invalid_argument("BridgingConstraint: tie nodes and weights differ in count");
    for (std::size_t k = 0; k < tie.nodes.size(); ++k) {
      if (tie.nodes[k] >= m_C.size() || !(m_C[tie.nodes[k]] > 0))
        throw std::invalid_argument("BridgingConstraint: tie " + std::to_string(t) +
                                    " names a node without positive weighted mass");
      ties_at_node[tie.nodes[k]].push_back({t, tie.weights[k]});
    }
  }
  std::map<std::pair<std::size_t, std::size_t>, double> entries;
  for (std::size_t t = 0; t < ties_.size(); ++t)
    entries[{t, t}] += inv_mass_lattice_[ties_[t].particle];
  for (const auto& [node, list] : ties_at_node)
    for (const auto& [a, wa] : list)
      for (const auto& [b, wb] : list)
        entries[{a, b}] += wa * wb * inv_mass_continuum_[node];
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size());
  for (const auto& [ij, value] : entries)
    triplets.emplace_back(static_cast<int>(ij.first), static_cast<int>(ij.second), value);
  const int n = static_cast<int>(ties_.size());
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  if (n > 0) {
    solver_.compute(A);
    if (solver_.info() != Eigen::Success)
      throw std::invalid_argument("BridgingConstraint: the constraint matrix is singular");
  }
}

void BridgingConstraint::correct(std::vector<double>& vL, std::vector<double>& vC) const {
  const int n = static_cast<int>(ties_.size());
  if (n == 0) return;
  const std::size_t C = static_cast<std::size_t>(components_);
  // Every component at once: one pass over the factor for all right-hand sides.
  Eigen::MatrixXd g(n, components_);
  for (int t = 0; t < n; ++t) {
    const Tie& tie = ties_[static_cast<std::size_t>(t)];
    for (std::size_t c = 0; c < C; ++c) {
      double v = vL[tie.particle * C + c];
      for (std::size_t k = 0; k < tie.nodes.size(); ++k)
        v -= tie.weights[k] * vC[tie.nodes[k] * C + c];
      g(t, static_cast<int>(c)) = v;
    }
  }
  const Eigen::MatrixXd mu = solver_.solve(g);
  for (int t = 0; t < n; ++t) {
    const Tie& tie = ties_[static_cast<std::size_t>(t)];
    for (std::size_t c = 0; c < C; ++c) {
      const double m = mu(t, static_cast<int>(c));
      vL[tie.particle * C + c] -= inv_mass_lattice_[tie.particle] * m;
      for (std::size_t k = 0; k < tie.nodes.size(); ++k)
        vC[tie.nodes[k] * C + c] += inv_mass_continuum_[tie.nodes[k]] * tie.weights[k] * m;
    }
  }
}

double BridgingConstraint::mismatch(const std::vector<double>& xL,
                                    const std::vector<double>& xC) const {
  const std::size_t C = static_cast<std::size_t>(components_);
  double worst = 0;
  for (const Tie& tie : ties_)
    for (std::size_t c = 0; c < C; ++c) {
      double g = xL[tie.particle * C + c];
      for (std::size_t k = 0; k < tie.nodes.size(); ++k)
        g -= tie.weights[k] * xC[tie.nodes[k] * C + c];
      worst = std::max(worst, std::abs(g));
    }
  return worst;
}

} // namespace sb::coupling
