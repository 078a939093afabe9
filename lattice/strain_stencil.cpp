#include "lattice/strain_stencil.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace sb::lattice {

Eigen::Matrix3d stencil_inverse(const Eigen::Matrix3d& A, double rank_tolerance, int& rank,
                                double& eigen_ratio) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
  const Eigen::Vector3d lambda = eig.eigenvalues(); // ascending
  const double lmax = lambda(2);
  Eigen::Matrix3d Ainv = Eigen::Matrix3d::Zero();
  rank = 0;
  for (int a = 0; a < 3; ++a) {
    if (lmax > 0 && lambda(a) > rank_tolerance * lmax) {
      const Eigen::Vector3d v = eig.eigenvectors().col(a);
      Ainv += v * v.transpose() / lambda(a);
      ++rank;
    }
  }
  eigen_ratio = lmax > 0 ? std::max(lambda(0), 0.0) / lmax : 0.0;
  return Ainv;
}

namespace {
// d_pk = X_k - X_p for adjacency entry q of p.
Eigen::Vector3d entry_offset(const double* X, const Adjacency& adjacency, std::size_t p, int q) {
  const int k = adjacency.neighbour[q];
  return {X[3 * k] - X[3 * p], X[3 * k + 1] - X[3 * p + 1], X[3 * k + 2] - X[3 * p + 2]};
}
} // namespace

Eigen::Matrix3d stencil_matrix(const double* X, const Adjacency& adjacency, std::size_t p) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (int q = adjacency.row[p]; q < adjacency.row[p + 1]; ++q) {
    const Eigen::Vector3d d = entry_offset(X, adjacency, p, q);
    A += d * d.transpose();
  }
  return A;
}

int reverse_entry(const Adjacency& adjacency, std::size_t p, int q) {
  const auto& nbr = adjacency.neighbour;
  const int k = nbr[q];
  const auto first = nbr.begin() + adjacency.row[k], last = nbr.begin() + adjacency.row[k + 1];
  return static_cast<int>(std::lower_bound(first, last, static_cast<int>(p)) - nbr.begin());
}

StrainStencil build_strain_stencil(const Particles& particles, const Adjacency& adjacency,
                                   double rank_tolerance, int threads) {
  const long n = static_cast<long>(particles.size());
  const auto& X = particles.position;
  StrainStencil s;
  s.grad.assign(3 * adjacency.neighbour.size(), 0.0);
  s.grad_sum.assign(3 * n, 0.0);
  // Contiguous particle ranges, one per thread; the rank-deficient lists joined in order.
  const int nt = std::max(1, threads);
  std::vector<std::vector<int>> deficient(nt);
  double min_ratio = s.min_eigen_ratio;
#pragma omp parallel for num_threads(nt) schedule(static, 1) reduction(min : min_ratio)
  for (int t = 0; t < nt; ++t)
    for (long p = n * t / nt; p < n * (t + 1) / nt; ++p) {
      const int b = adjacency.row[p], e = adjacency.row[p + 1];
      const Eigen::Matrix3d A = stencil_matrix(X.data(), adjacency, p);
      int rank = 0;
      double ratio = 0;
      const Eigen::Matrix3d Ainv = stencil_inverse(A, rank_tolerance, rank, ratio);
      if (rank < 3) deficient[t].push_back(static_cast<int>(p));
      min_ratio = std::min(min_ratio, ratio);
      for (int q = b; q < e; ++q) {
        const Eigen::Vector3d g = Ainv * entry_offset(X.data(), adjacency, p, q);
        for (int a = 0; a < 3; ++a) {
          s.grad[3 * q + a] = static_cast<StencilScalar>(g(a));
          s.grad_sum[3 * p + a] += s.grad[3 * q + a]; // the stored (rounded) gradients' sum
        }
      }
    }
  s.min_eigen_ratio = min_ratio;
  for (const auto& d : deficient)
    s.rank_deficient.insert(s.rank_deficient.end(), d.begin(), d.end());
  // The reverse gradients stored next to the forward ones: the conservative shear force needs
  // g_kp at particle p, and fetching it from the entry (k -> p) would miss the cache. That entry
  // is found in k's row, sorted by neighbour (a search here, not a stored index per entry).
  s.grad_reverse.resize(s.grad.size());
#pragma omp parallel for num_threads(nt) schedule(static)
  for (long p = 0; p < n; ++p)
    for (int q = adjacency.row[p]; q < adjacency.row[p + 1]; ++q) {
      const int back = reverse_entry(adjacency, p, q);
      for (int a = 0; a < 3; ++a)
        s.grad_reverse[3 * q + a] = s.grad[3 * back + a];
    }
  return s;
}

} // namespace sb::lattice
