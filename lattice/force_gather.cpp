#include "lattice/force_gather.hpp"

#include "lattice/vec4.hpp"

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
  const BondScalar* geo = L.bonds.geometry.data(); // n, l
  const BondScalar* kn = L.bonds.kn.data();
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
        const BondScalar* g = geo + 4 * b;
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

namespace {

struct GatherArrays {
  const int* row;
  const int* nbr;
  const double* gsum;
  const StencilScalar* grev;
  const double* H;
  double* force;
  int last; // the last adjacency entry (prefetches stop there)
};

// Particles [p0, p1): F_p = H_p sum_k g_pk - sum_k H_k g_kp, with H_k g_kp as three vector
// multiplies and adds over H_k's columns (lanes x, y, z), in the order of the scalar expression
// ((H_x g_x + H_y g_y) + H_z g_z per component: the same bits).
SB_INLINE void multibody_of(const GatherArrays& A, long p0, long p1) {
  // (locals: the stores to the forces could alias A's fields, which would then be loaded again)
  const int* row = A.row;
  const int* nbr = A.nbr;
  const double* gsum = A.gsum;
  const StencilScalar* grev = A.grev;
  const double* H = A.H;
  double* force = A.force;
  const int last = A.last;
  for (long p = p0; p < p1; ++p) {
    v4d F = splat(0.0);
    for (int q = row[p]; q < row[p + 1]; ++q) {
      __builtin_prefetch(H + 6 * nbr[std::min(q + kNeighbourPrefetch, last)]);
      v4d c0, c1, c2;
      sym_columns(H + 6 * nbr[q], c0, c1, c2);
      const StencilScalar* gk = grev + 3 * q; // g_kp
      F -= c0 * splat(gk[0]) + c1 * splat(gk[1]) + c2 * splat(gk[2]);
    }
    // H_p sum_k g_pk: one tensor-vector product with the precomputed sum.
    v4d c0, c1, c2;
    sym_columns(H + 6 * p, c0, c1, c2);
    const double* a = gsum + 3 * p;
    const v4d total = F + c0 * splat(a[0]) + c1 * splat(a[1]) + c2 * splat(a[2]);
    double* f = force + 3 * p;
    for (int c = 0; c < 3; ++c)
      f[c] += total[c];
  }
}

__attribute__((target("avx2"))) void multibody_avx2(const GatherArrays& A, long p0, long p1) {
  multibody_of(A, p0, p1);
}
void multibody_baseline(const GatherArrays& A, long p0, long p1) {
  multibody_of(A, p0, p1);
}

} // namespace

void add_multibody_shear_forces(const Lattice& L, const double* H, double* force, int threads) {
  const long n = static_cast<long>(L.particle_count());
  const GatherArrays A{L.adjacency.row.data(),
                       L.adjacency.neighbour.data(),
                       L.stencil.grad_sum.data(),
                       L.stencil.grad_reverse.data(),
                       H,
                       force,
                       n > 0 ? L.adjacency.row[n] - 1 : 0};
  const auto kernel = cpu_has_avx2() ? multibody_avx2 : multibody_baseline;
  const int nt = std::max(1, threads);
  // (A team smaller than asked for takes the missing threads' parts in turn.)
#pragma omp parallel num_threads(nt)
  for (int t = omp_thread(); t < nt; t += omp_team_size())
    kernel(A, n * t / nt, n * (t + 1) / nt);
}

} // namespace sb::lattice
