#include "lattice/local_stiffness.hpp"

#include "lattice/bond_kinematics.hpp"
#include "lattice/strain_stencil.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sb::lattice {

PatchStiffness patch_stiffness(const Lattice& L, const std::vector<unsigned char>& keep, int p,
                               double margin) {
  const auto& A = L.adjacency;
  const double* X = L.particles.position.data();
  // P: p and its kept neighbours (the probed particles); S: every particle whose strain a
  // displacement of P changes (P and the kept neighbours of P).
  std::vector<int> P{p};
  for (int q = A.row[p]; q < A.row[p + 1]; ++q)
    if (keep[A.neighbour[q]]) P.push_back(A.neighbour[q]);
  // Index of each particle in P and in S (-1: not in it), reset before returning.
  thread_local std::vector<int> p_index, s_index;
  if (p_index.size() != L.particle_count()) {
    p_index.assign(L.particle_count(), -1);
    s_index.assign(L.particle_count(), -1);
  }
  for (std::size_t i = 0; i < P.size(); ++i)
    p_index[P[i]] = s_index[P[i]] = static_cast<int>(i);
  std::vector<int> S = P;
  for (const int r : P)
    for (int q = A.row[r]; q < A.row[r + 1]; ++q) {
      const int k = A.neighbour[q];
      if (keep[k] && s_index[k] < 0) {
        s_index[k] = static_cast<int>(S.size());
        S.push_back(k);
      }
    }
  struct Reset {
    const std::vector<int>& S;
    ~Reset() {
      for (const int r : S)
        p_index[r] = s_index[r] = -1;
    }
  } reset{S};
  const int n = 3 * static_cast<int>(P.size());

  // Strain of each particle of S under each probe (a unit displacement of one particle of P along
  // one axis): eps_r = sym(sum_k u_k (x) g_rk - u_r (x) sum_k g_rk), the stencils over the kept
  // neighbours; 6 values (xx yy zz yz xz xy) per (particle of S, probe), with the probes that
  // give it a non-zero strain listed.
  std::vector<double> eps(S.size() * n * 6, 0.0);
  std::vector<std::vector<int>> probes(S.size());
  const auto add_sym = [&](int s, int particle_of_p, const Eigen::Vector3d& g, double sign) {
    for (int a = 0; a < 3; ++a) {
      const int c = 3 * particle_of_p + a;
      double* e = &eps[(s * n + c) * 6];
      e[a] += sign * g(a); // (e_a (x) g)_aa
      // Off-diagonal tensor components 1/2 (e_a g_b + e_b g_a): yz (1,2), xz (0,2), xy (0,1).
      const int pairs[3][2] = {{1, 2}, {0, 2}, {0, 1}};
      for (int o = 0; o < 3; ++o) {
        const int i = pairs[o][0], j = pairs[o][1];
        if (a == i) e[3 + o] += sign * 0.5 * g(j);
        if (a == j) e[3 + o] += sign * 0.5 * g(i);
      }
      probes[s].push_back(c);
    }
  };
  for (std::size_t s = 0; s < S.size(); ++s) {
    const int r = S[s];
    Eigen::Matrix3d Ar = Eigen::Matrix3d::Zero();
    for (int q = A.row[r]; q < A.row[r + 1]; ++q) {
      const int k = A.neighbour[q];
      if (!keep[k]) continue;
      const Eigen::Vector3d d(X[3 * k] - X[3 * r], X[3 * k + 1] - X[3 * r + 1],
                              X[3 * k + 2] - X[3 * r + 2]);
      Ar += d * d.transpose();
    }
    int rank = 0;
    double ratio = 0;
    const Eigen::Matrix3d inv = stencil_inverse(Ar, 1e-6, rank, ratio);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int q = A.row[r]; q < A.row[r + 1]; ++q) {
      const int k = A.neighbour[q];
      if (!keep[k]) continue;
      const Eigen::Vector3d g =
          inv * Eigen::Vector3d(X[3 * k] - X[3 * r], X[3 * k + 1] - X[3 * r + 1],
                                X[3 * k + 2] - X[3 * r + 2]);
      sum += g;
      if (p_index[k] >= 0) add_sym(static_cast<int>(s), p_index[k], g, 1.0);
    }
    if (p_index[r] >= 0) add_sym(static_cast<int>(s), p_index[r], sum, -1.0);
    std::sort(probes[s].begin(), probes[s].end());
    probes[s].erase(std::unique(probes[s].begin(), probes[s].end()), probes[s].end());
  }

  // K_PP = sum over the bonds that see P of k_n delta delta^T + k_s s . s^T (energy
  // 1/2 k_n delta^2 + 1/2 k_s |s|^2 per bond, bond_kinematics.hpp).
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> bonds;
  for (const int r : S)
    for (int q = A.row[r]; q < A.row[r + 1]; ++q)
      if (keep[A.neighbour[q]]) bonds.push_back(A.bond[q]);
  std::sort(bonds.begin(), bonds.end());
  bonds.erase(std::unique(bonds.begin(), bonds.end()), bonds.end());
  static const double zero[6] = {0, 0, 0, 0, 0, 0};
  std::vector<int> cols;
  std::vector<std::array<double, 4>> value; // delta, s per column
  for (const int b : bonds) {
    const int i = L.bonds.i[b], j = L.bonds.j[b];
    const auto nb = L.bonds.normal(b);
    const double l = L.bonds.length(b), kn = L.bonds.kn[b], ks = L.bonds.ks[b];
    const int si = s_index[i], sj = s_index[j];
    cols.clear();
    for (const int sx : {si, sj})
      if (sx >= 0) cols.insert(cols.end(), probes[sx].begin(), probes[sx].end());
    for (const int e : {i, j})
      if (p_index[e] >= 0)
        for (int a = 0; a < 3; ++a)
          cols.push_back(3 * p_index[e] + a);
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    value.resize(cols.size());
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const int c = cols[k], owner = c / 3, axis = c % 3;
      const double ni = P[owner] == i ? -nb[axis] : 0.0, nj = P[owner] == j ? nb[axis] : 0.0;
      value[k][0] = ni + nj;
      const double* ei = si >= 0 ? &eps[(si * n + c) * 6] : zero;
      const double* ej = sj >= 0 ? &eps[(sj * n + c) * 6] : zero;
      shear_deformation(ei, ej, nb.data(), l, &value[k][1]);
    }
    for (std::size_t a = 0; a < cols.size(); ++a)
      for (std::size_t c = 0; c < cols.size(); ++c)
        K(cols[a], cols[c]) += kn * value[a][0] * value[c][0] +
                               ks * (value[a][1] * value[c][1] + value[a][2] * value[c][2] +
                                     value[a][3] * value[c][3]);
  }

  PatchStiffness out;
  // Screen with a Cholesky factorisation of K - margin x max diag: it succeeds exactly when every
  // eigenvalue is above margin x max diag (~10x cheaper than the eigenvalues).
  const double limit = margin * K.diagonal().maxCoeff();
  if (std::isfinite(margin)) {
    Eigen::LLT<Eigen::MatrixXd> llt(K - limit * Eigen::MatrixXd::Identity(n, n));
    if (llt.info() == Eigen::Success) {
      out.lambda_min = out.lambda_max = std::numeric_limits<double>::quiet_NaN();
      out.definite = true;
      return out;
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
  out.lambda_min = eig.eigenvalues()(0);
  out.lambda_max = eig.eigenvalues()(n - 1);
  out.definite = out.lambda_min > (std::isfinite(margin) ? limit : 0.0);
  const Eigen::VectorXd mode = eig.eigenvectors().col(0);
  double best = -1;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double share = mode.segment<3>(3 * i).squaredNorm();
    if (share > best) {
      best = share;
      out.dominant = P[i];
    }
  }
  return out;
}

} // namespace sb::lattice
