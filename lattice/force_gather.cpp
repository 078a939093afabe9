#include "lattice/force_gather.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb::lattice {

void linear_normal_spring_forces(const Lattice& L, const double* u, double* force,
                                 std::vector<double>& scratch, int threads) {
  // One pass over the bonds in storage order (by body, then i, then j: the bond arrays stream and
  // u, force are touched near i and j); each bond's force added to i and taken from j. Thread
  // t > 0 adds into its own slice of `scratch`; the slices are summed at the end.
  const int* bi = L.bonds.i.data();
  const int* bj = L.bonds.j.data();
  const double* geo = L.bonds.geometry.data(); // n, l
  const double* kn = L.bonds.kn.data();
  const long nb = static_cast<long>(L.bond_count());
  const std::size_t n3 = 3 * L.particle_count();
  const int nt = std::max(1, threads);
  scratch.assign(n3 * (nt - 1), 0.0);
  std::fill(force, force + n3, 0.0);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_thread();
    double* f = t == 0 ? force : scratch.data() + n3 * (t - 1);
    const long b1 = nb * (t + 1) / nt;
    long b = nb * t / nt;
    while (b < b1) {
      // A run of bonds with the same i: its force stays in registers (a store per bond would
      // chain every bond on the previous one's store).
      const int i = bi[b];
      const double ui0 = u[3 * i], ui1 = u[3 * i + 1], ui2 = u[3 * i + 2];
      double Fi0 = 0, Fi1 = 0, Fi2 = 0;
      for (; b < b1 && bi[b] == i; ++b) {
        const double* g = geo + 4 * b;
        const double* uj = u + 3 * bj[b];
        const double fn =
            kn[b] * ((uj[0] - ui0) * g[0] + (uj[1] - ui1) * g[1] + (uj[2] - ui2) * g[2]);
        const double F0 = fn * g[0], F1 = fn * g[1], F2 = fn * g[2];
        double* fj = f + 3 * bj[b];
        fj[0] -= F0;
        fj[1] -= F1;
        fj[2] -= F2;
        Fi0 += F0;
        Fi1 += F1;
        Fi2 += F2;
      }
      f[3 * i] += Fi0;
      f[3 * i + 1] += Fi1;
      f[3 * i + 2] += Fi2;
    }
  }
  for (int t = 1; t < nt; ++t) {
    const double* f = scratch.data() + n3 * (t - 1);
    for (std::size_t k = 0; k < n3; ++k)
      force[k] += f[k];
  }
}

void add_multibody_shear_forces(const Lattice& L, const double* H, double* force, int threads) {
  const int* row = L.adjacency.row.data();
  const int* nbr = L.adjacency.neighbour.data();
  const double* gsum = L.stencil.grad_sum.data();
  const StencilScalar* grev = L.stencil.grad_reverse.data();
  const long n = static_cast<long>(L.particle_count());
  const int last = n > 0 ? row[n] - 1 : 0;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long p = 0; p < n; ++p) {
    const double* Hp = H + 6 * p;
    // H_p sum_k g_pk: one tensor-vector product with the precomputed sum.
    const double a0 = gsum[3 * p], a1 = gsum[3 * p + 1], a2 = gsum[3 * p + 2];
    double F0 = 0, F1 = 0, F2 = 0;
    for (int q = row[p]; q < row[p + 1]; ++q) {
      __builtin_prefetch(H + 6 * nbr[std::min(q + kNeighbourPrefetch, last)]);
      const double* Hk = H + 6 * nbr[q];
      const StencilScalar* gk = grev + 3 * q; // g_kp
      F0 -= Hk[0] * gk[0] + Hk[5] * gk[1] + Hk[4] * gk[2];
      F1 -= Hk[5] * gk[0] + Hk[1] * gk[1] + Hk[3] * gk[2];
      F2 -= Hk[4] * gk[0] + Hk[3] * gk[1] + Hk[2] * gk[2];
    }
    force[3 * p] += F0 + Hp[0] * a0 + Hp[5] * a1 + Hp[4] * a2;
    force[3 * p + 1] += F1 + Hp[5] * a0 + Hp[1] * a1 + Hp[3] * a2;
    force[3 * p + 2] += F2 + Hp[4] * a0 + Hp[3] * a1 + Hp[2] * a2;
  }
}

} // namespace sb::lattice
