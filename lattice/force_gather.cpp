#include "lattice/force_gather.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb::lattice {

namespace {

template <ShearForm Form>
void gather(const Lattice& L, const BondForces& bf, double* force, double* hstress, int threads) {
  const int* row = L.adjacency.row.data();
  const int* bond = L.adjacency.bond.data();
  const signed char* side = L.adjacency.side.data();
  const double* geo = L.bonds.geometry.data(); // n, l
  const double* fp = bf.packed.data();         // f_n, f_s
  const long n = static_cast<long>(L.particle_count());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long p = 0; p < n; ++p) {
    double F0 = 0, F1 = 0, F2 = 0;
    double Hxx = 0, Hyy = 0, Hzz = 0, Hyz = 0, Hxz = 0, Hxy = 0;
    for (int q = row[p]; q < row[p + 1]; ++q) {
      const double* g = geo + 4 * bond[q];
      const double* f = fp + 4 * bond[q];
      const double sign = side[q];
      const double sfn = sign * f[0];
      if constexpr (Form == ShearForm::paper) {
        F0 += sfn * g[0] + sign * f[1];
        F1 += sfn * g[1] + sign * f[2];
        F2 += sfn * g[2] + sign * f[3];
      } else {
        F0 += sfn * g[0];
        F1 += sfn * g[1];
        F2 += sfn * g[2];
      }
      if constexpr (Form == ShearForm::conservative) {
        // 1/2 T_b = 1/2 l sym(f_s (x) n); the same for both ends (f_s and n flip together).
        const double h = 0.5 * g[3];
        Hxx += h * f[1] * g[0];
        Hyy += h * f[2] * g[1];
        Hzz += h * f[3] * g[2];
        Hyz += 0.5 * h * (f[2] * g[2] + f[3] * g[1]);
        Hxz += 0.5 * h * (f[1] * g[2] + f[3] * g[0]);
        Hxy += 0.5 * h * (f[1] * g[1] + f[2] * g[0]);
      }
    }
    force[3 * p] = F0;
    force[3 * p + 1] = F1;
    force[3 * p + 2] = F2;
    if constexpr (Form == ShearForm::conservative) {
      double* H = hstress + 6 * p;
      H[0] = Hxx;
      H[1] = Hyy;
      H[2] = Hzz;
      H[3] = Hyz;
      H[4] = Hxz;
      H[5] = Hxy;
    }
  }
}

} // namespace

void gather_bond_forces(ShearForm form, const Lattice& L, const BondForces& bf, double* force,
                        double* hstress, int threads) {
  if (form == ShearForm::paper)
    gather<ShearForm::paper>(L, bf, force, hstress, threads);
  else if (form == ShearForm::none)
    gather<ShearForm::none>(L, bf, force, hstress, threads);
  else
    gather<ShearForm::conservative>(L, bf, force, hstress, threads);
}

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
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long p = 0; p < n; ++p) {
    const double* Hp = H + 6 * p;
    // H_p sum_k g_pk: one tensor-vector product with the precomputed sum.
    const double a0 = gsum[3 * p], a1 = gsum[3 * p + 1], a2 = gsum[3 * p + 2];
    double F0 = 0, F1 = 0, F2 = 0;
    for (int q = row[p]; q < row[p + 1]; ++q) {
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
