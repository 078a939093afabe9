#include "lattice/strain_sweep.hpp"

#include <algorithm>

namespace sb::lattice {

void compute_local_strains(const Adjacency& adjacency, const StrainStencil& stencil,
                           const double* u, double* strain, double* force_to_clear,
                           double* hstress_to_clear, std::size_t particle_count, int threads) {
  const int* row = adjacency.row.data();
  const int* nb = adjacency.neighbour.data();
  const StencilScalar* g = stencil.grad.data();
  const long n = static_cast<long>(particle_count);
  const int last = n > 0 ? row[n] - 1 : 0;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long p = 0; p < n; ++p) {
    const double up0 = u[3 * p], up1 = u[3 * p + 1], up2 = u[3 * p + 2];
    // G = sum_k du_k (x) g_k (full displacement gradient), then its symmetric part.
    double G00 = 0, G01 = 0, G02 = 0, G10 = 0, G11 = 0, G12 = 0, G20 = 0, G21 = 0, G22 = 0;
    for (int q = row[p]; q < row[p + 1]; ++q) {
      const int k = nb[q];
      __builtin_prefetch(u + 3 * nb[std::min(q + kNeighbourPrefetch, last)]);
      const double d0 = u[3 * k] - up0, d1 = u[3 * k + 1] - up1, d2 = u[3 * k + 2] - up2;
      const double g0 = g[3 * q], g1 = g[3 * q + 1], g2 = g[3 * q + 2];
      G00 += d0 * g0;
      G01 += d0 * g1;
      G02 += d0 * g2;
      G10 += d1 * g0;
      G11 += d1 * g1;
      G12 += d1 * g2;
      G20 += d2 * g0;
      G21 += d2 * g1;
      G22 += d2 * g2;
    }
    double* e = strain + 6 * p;
    e[0] = G00;
    e[1] = G11;
    e[2] = G22;
    e[3] = 0.5 * (G12 + G21);
    e[4] = 0.5 * (G02 + G20);
    e[5] = 0.5 * (G01 + G10);
    if (force_to_clear)
      for (int a = 0; a < 3; ++a)
        force_to_clear[3 * p + a] = 0.0;
    if (hstress_to_clear)
      for (int c = 0; c < 6; ++c)
        hstress_to_clear[6 * p + c] = 0.0;
  }
}

} // namespace sb::lattice
