#include "lattice/strain_sweep.hpp"

#include "lattice/thread_partition.hpp"
#include "lattice/vec4.hpp"

#include <algorithm>

namespace sb::lattice {
namespace {

struct StrainArrays {
  const int* row;
  const int* nb;
  const StencilScalar* g;
  const double* u;
  double* strain;
  double* force_to_clear;
  double* hstress_to_clear;
  int last; // the last adjacency entry (prefetches stop there)
};

// Particles [p0, p1). G = sum_k du_k (x) g_k (the full displacement gradient) kept as its three
// columns C_b = sum_k du_k g_kb (lanes x, y, z; lane 3 stays 0): per entry one vector difference
// and three vector multiplies and adds instead of nine scalar ones, each G_ab summed over the
// entries in the same order as a scalar loop would (the same bits).
SB_INLINE void strains_of(const StrainArrays& A, long p0, long p1) {
  // (locals: the stores to the strains could alias A's fields, which would then be loaded again)
  const int* row = A.row;
  const int* nb = A.nb;
  const StencilScalar* g = A.g;
  const double* u = A.u;
  double* strain = A.strain;
  double* force_to_clear = A.force_to_clear;
  double* hstress_to_clear = A.hstress_to_clear;
  const int last = A.last;
  for (long p = p0; p < p1; ++p) {
    const v4d up = load3(u + 3 * p);
    v4d C0 = splat(0.0), C1 = splat(0.0), C2 = splat(0.0);
    for (int q = row[p]; q < row[p + 1]; ++q) {
      __builtin_prefetch(u + 3 * nb[std::min(q + kNeighbourPrefetch, last)]);
      const v4d d = load3(u + 3 * nb[q]) - up;
      C0 += d * splat(g[3 * q]);
      C1 += d * splat(g[3 * q + 1]);
      C2 += d * splat(g[3 * q + 2]);
    }
    store_sym(strain + 6 * p, C0, C1, C2);
    if (force_to_clear)
      for (int a = 0; a < 3; ++a)
        force_to_clear[3 * p + a] = 0.0;
    if (hstress_to_clear)
      for (int c = 0; c < 6; ++c)
        hstress_to_clear[6 * p + c] = 0.0;
  }
}

__attribute__((target("avx2"))) void strains_avx2(const StrainArrays& A, long p0, long p1) {
  strains_of(A, p0, p1);
}
void strains_baseline(const StrainArrays& A, long p0, long p1) {
  strains_of(A, p0, p1);
}

} // namespace

void compute_local_strains(const Adjacency& adjacency, const StrainStencil& stencil,
                           const double* u, double* strain, double* force_to_clear,
                           double* hstress_to_clear, std::size_t particle_count, int threads) {
  const long n = static_cast<long>(particle_count);
  const StrainArrays A{adjacency.row.data(),
                       adjacency.neighbour.data(),
                       stencil.grad.data(),
                       u,
                       strain,
                       force_to_clear,
                       hstress_to_clear,
                       n > 0 ? adjacency.row[n] - 1 : 0};
  const auto kernel = cpu_has_avx2() ? strains_avx2 : strains_baseline;
  const int nt = std::max(1, threads);
  // (A team smaller than asked for takes the missing threads' parts in turn.)
#pragma omp parallel num_threads(nt)
  for (int t = omp_thread(); t < nt; t += omp_team_size())
    kernel(A, n * t / nt, n * (t + 1) / nt);
}

} // namespace sb::lattice
