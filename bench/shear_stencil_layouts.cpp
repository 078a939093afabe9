// What the conservative shear's stencil storage costs and buys: the headline lattice, one thread,
// the two stencil passes of every step (the local strains, then the multi-body shear force from
// the particles' H) timed side by side in one process in three layouts:
//  - shipped: g_pk and g_kp both stored per adjacency entry in single precision (2 x 12 bytes
//    per entry), streamed by both passes (compute_local_strains, add_multibody_shear_forces);
//  - reverse index: g_pk only, and per entry the index of the entry (k -> p), where the force
//    pass reads g_kp (4 bytes per entry instead of 12; a fetch into k's row per entry);
//  - no entry stencil: A_p^+ per particle (g_pk = A_p^+ d_pk is never stored): the strain is
//    sym(V_p A_p^+), V_p = sum_k (u_k - u_p) (x) d_pk, and the force pass first forms
//    M_k = H_k A_k^+ per particle, then F_p += sum_k M_k d_pk, d_pk = X_k - X_p (reference
//    positions read per entry instead of g). The same model in exact arithmetic, with the
//    gradients in double instead of float (here H_p's own term keeps the stored float sum
//    sum_k g_pk; a layout without entries would form it in double, 1e-7 closer still).
// Inputs: a smooth displacement field and a smooth H field (fixed), the same for every layout.
// Printed per layout: ms per step of each pass, ratio to the shipped layout, the stencil's bytes
// per particle, and the largest difference of strain and force against the shipped layout
// (reverse index: 0, the same numbers; no entry stencil: float rounding of g). Layouts are
// interleaved (each round in another order) and each figure is its best of `rounds` (the machine
// may be shared).
//
// usage: shear_stencil_layouts [CASE] [steps=20] [rounds=5]
#include "lattice/force_gather.hpp"
#include "lattice/lattice_scene.hpp"
#include "lattice/strain_stencil.hpp"
#include "lattice/strain_sweep.hpp"
#include "lattice/vec4.hpp"
#include "workbench/input/case_file.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::lattice;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The alternative layouts' data, built from the shipped lattice.
struct AltStencil {
  std::vector<int> reverse; // per entry (p -> k): the entry (k -> p)
  std::vector<double> ainv; // A_p^+, 9 per particle (row-major)
  std::vector<double> M;    // work: H_p A_p^+ as 3 padded columns, 12 per particle
};

AltStencil alt_stencil(const Lattice& L) {
  const auto& A = L.adjacency;
  const std::size_t n = L.particle_count();
  AltStencil s;
  s.reverse.resize(A.neighbour.size());
  s.ainv.resize(9 * n);
  s.M.resize(12 * n);
  for (std::size_t p = 0; p < n; ++p) {
    for (int q = A.row[p]; q < A.row[p + 1]; ++q)
      s.reverse[q] = reverse_entry(A, p, q);
    int rank = 0;
    double ratio = 0;
    const Eigen::Matrix3d Ai = stencil_inverse(stencil_matrix(L.particles.position.data(), A, p),
                                               kStencilRankTolerance, rank, ratio);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        s.ainv[9 * p + 3 * r + c] = Ai(r, c);
  }
  return s;
}

// f_p += F + H_p sum_k g_pk (the particle's own term, with the stored sum).
SB_INLINE void add_own_term(const double* H, const double* gsum, long p, v4d F, double* f) {
  v4d c0, c1, c2;
  sym_columns(H + 6 * p, c0, c1, c2);
  const double* a = gsum + 3 * p;
  const v4d total = F + c0 * splat(a[0]) + c1 * splat(a[1]) + c2 * splat(a[2]);
  for (int c = 0; c < 3; ++c)
    f[3 * p + c] += total[c];
}

// Reverse index: F_p = H_p sum_k g_pk - sum_k H_k g_kp with g_kp read at the reverse entry.
SB_INLINE void force_reverse(const Lattice& L, const AltStencil& S, const double* H, double* f) {
  const int* row = L.adjacency.row.data();
  const int* nbr = L.adjacency.neighbour.data();
  const int* rev = S.reverse.data();
  const float* g = L.stencil.grad.data();
  const double* gsum = L.stencil.grad_sum.data();
  const long n = static_cast<long>(L.particle_count());
  const int last = row[n] - 1;
  for (long p = 0; p < n; ++p) {
    v4d F = splat(0.0);
    for (int q = row[p]; q < row[p + 1]; ++q) {
      const int ahead = std::min(q + kNeighbourPrefetch, last);
      __builtin_prefetch(H + 6 * nbr[ahead]);
      __builtin_prefetch(g + 3 * rev[ahead]);
      v4d c0, c1, c2;
      sym_columns(H + 6 * nbr[q], c0, c1, c2);
      const float* gk = g + 3 * rev[q];
      F -= c0 * splat(gk[0]) + c1 * splat(gk[1]) + c2 * splat(gk[2]);
    }
    add_own_term(H, gsum, p, F, f);
  }
}

// No entry stencil: eps_p = sym(V_p A_p^+).
SB_INLINE void strains_no_entries(const Lattice& L, const AltStencil& S, const double* u,
                                  double* e) {
  const int* row = L.adjacency.row.data();
  const int* nbr = L.adjacency.neighbour.data();
  const double* X = L.particles.position.data();
  const long n = static_cast<long>(L.particle_count());
  const int last = row[n] - 1;
  for (long p = 0; p < n; ++p) {
    const v4d up = load3(u + 3 * p);
    const double* xp = X + 3 * p;
    v4d V0 = splat(0.0), V1 = splat(0.0), V2 = splat(0.0);
    for (int q = row[p]; q < row[p + 1]; ++q) {
      const int ahead = nbr[std::min(q + kNeighbourPrefetch, last)];
      __builtin_prefetch(u + 3 * ahead);
      __builtin_prefetch(X + 3 * ahead);
      const int k = nbr[q];
      const v4d du = load3(u + 3 * k) - up;
      const double* xk = X + 3 * k;
      V0 += du * splat(xk[0] - xp[0]);
      V1 += du * splat(xk[1] - xp[1]);
      V2 += du * splat(xk[2] - xp[2]);
    }
    const double* Ai = &S.ainv[9 * p];
    store_sym(e + 6 * p, V0 * splat(Ai[0]) + V1 * splat(Ai[3]) + V2 * splat(Ai[6]),
              V0 * splat(Ai[1]) + V1 * splat(Ai[4]) + V2 * splat(Ai[7]),
              V0 * splat(Ai[2]) + V1 * splat(Ai[5]) + V2 * splat(Ai[8]));
  }
}

// No entry stencil: M_k = H_k A_k^+, then F_p = H_p sum_k g_pk + sum_k M_k d_pk.
SB_INLINE void force_no_entries(const Lattice& L, AltStencil& S, const double* H, double* f) {
  const int* row = L.adjacency.row.data();
  const int* nbr = L.adjacency.neighbour.data();
  const double* X = L.particles.position.data();
  const double* gsum = L.stencil.grad_sum.data();
  const long n = static_cast<long>(L.particle_count());
  const int last = row[n] - 1;
  double* M = S.M.data();
  for (long p = 0; p < n; ++p) {
    v4d c0, c1, c2;
    sym_columns(H + 6 * p, c0, c1, c2);
    const double* Ai = &S.ainv[9 * p];
    store4(M + 12 * p, c0 * splat(Ai[0]) + c1 * splat(Ai[3]) + c2 * splat(Ai[6]));
    store4(M + 12 * p + 4, c0 * splat(Ai[1]) + c1 * splat(Ai[4]) + c2 * splat(Ai[7]));
    store4(M + 12 * p + 8, c0 * splat(Ai[2]) + c1 * splat(Ai[5]) + c2 * splat(Ai[8]));
  }
  for (long p = 0; p < n; ++p) {
    v4d F = splat(0.0);
    const double* xp = X + 3 * p;
    for (int q = row[p]; q < row[p + 1]; ++q) {
      const int ahead = nbr[std::min(q + kNeighbourPrefetch, last)];
      __builtin_prefetch(M + 12 * ahead);
      __builtin_prefetch(M + 12 * ahead + 8);
      __builtin_prefetch(X + 3 * ahead);
      const int k = nbr[q];
      const double* m = M + 12 * k;
      const double* xk = X + 3 * k;
      F += load4(m) * splat(xk[0] - xp[0]) + load4(m + 4) * splat(xk[1] - xp[1]) +
           load4(m + 8) * splat(xk[2] - xp[2]);
    }
    add_own_term(H, gsum, p, F, f);
  }
}

// The bench's kernels for AVX2, picked at run time as the library's are (vec4.hpp); the other
// build is this program's own baseline (x86-64, where the library's is x86-64-v2).
__attribute__((target("avx2"))) void force_reverse_avx2(const Lattice& L, const AltStencil& S,
                                                        const double* H, double* f) {
  force_reverse(L, S, H, f);
}
__attribute__((target("avx2"))) void strains_no_entries_avx2(const Lattice& L, const AltStencil& S,
                                                             const double* u, double* e) {
  strains_no_entries(L, S, u, e);
}
__attribute__((target("avx2"))) void force_no_entries_avx2(const Lattice& L, AltStencil& S,
                                                           const double* H, double* f) {
  force_no_entries(L, S, H, f);
}

struct Layout {
  std::string name;
  double strain_s = 1e300, force_s = 1e300; // best per step
  std::vector<double> e, f;                 // the last step's results
  double bytes_per_particle = 0;
};

template <class Strain, class Force>
void time_layout(Layout& lay, int steps, std::size_t n, Strain strain, Force force) {
  lay.e.assign(6 * n, 0.0);
  lay.f.assign(3 * n, 0.0);
  double ts = 0, tf = 0;
  for (int k = 0; k < steps; ++k) {
    const double t0 = now();
    strain(lay.e.data());
    ts += now() - t0;
    std::fill(lay.f.begin(), lay.f.end(), 0.0);
    const double t1 = now();
    force(lay.f.data());
    tf += now() - t1;
  }
  lay.strain_s = std::min(lay.strain_s, ts / steps);
  lay.force_s = std::min(lay.force_s, tf / steps);
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v)
    m = std::max(m, std::abs(x));
  return m;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

} // namespace

int main(int argc, char** argv) {
  const std::string case_file =
      argc > 1 && *argv[1] ? argv[1] : SB_SOURCE_DIR "/cases/zhao2021/lgg_385.toml";
  const int steps = std::max(1, argc > 2 ? std::atoi(argv[2]) : 20),
            rounds = std::max(1, argc > 3 ? std::atoi(argv[3]) : 5);
  const auto cache = default_cache_dir();
  const Scene scene = load_scene(case_file, {}, cache);
  const SceneModel model = build_scene_model(scene, cache, 1);
  const Lattice& L = model.lattice;
  const std::size_t n = L.particle_count();
  AltStencil S = alt_stencil(L);
  // Smooth fields (6 and 12 mm wavelengths): u of order 1 um, H of order 1 (both passes are
  // linear, so the scale is irrelevant).
  std::vector<double> u(3 * n), H(6 * n);
  for (std::size_t p = 0; p < n; ++p) {
    const double* X = &L.particles.position[3 * p];
    for (int a = 0; a < 3; ++a)
      u[3 * p + a] =
          1e-6 * std::sin(1047.2 * X[(a + 1) % 3] + a) * std::cos(1047.2 * X[(a + 2) % 3]);
    for (int c = 0; c < 6; ++c)
      H[6 * p + c] = std::cos(1047.2 * X[c % 3] + 0.7 * c) * std::sin(523.6 * X[(c + 1) % 3] + c);
  }
  const bool avx2 = cpu_has_avx2();
  const std::size_t entries = L.adjacency.neighbour.size();
  const double per_entry = static_cast<double>(entries) / static_cast<double>(n);
  std::printf("case %s: %zu particles, %zu bonds, %.2f entries per particle; one thread, %s "
              "kernels, %d steps a run, best of %d interleaved rounds\n",
              case_file.c_str(), n, L.bond_count(), per_entry, avx2 ? "AVX2" : "baseline", steps,
              rounds);

  std::vector<Layout> layouts(3);
  layouts[0].name = "shipped (g, g_rev float)";
  layouts[0].bytes_per_particle = 2 * 12 * per_entry + 24;
  layouts[1].name = "reverse index";
  layouts[1].bytes_per_particle = (12 + 4) * per_entry + 24;
  layouts[2].name = "A^+ per particle";
  layouts[2].bytes_per_particle = 9 * 8 + 12 * 8 + 24;
  const auto shipped_strain = [&](double* e) {
    compute_local_strains(L.adjacency, L.stencil, u.data(), e, nullptr, nullptr, n, 1);
  };
  const auto shipped_force = [&](double* f) { add_multibody_shear_forces(L, H.data(), f, 1); };
  const auto run = [&](int which) {
    if (which == 0) time_layout(layouts[0], steps, n, shipped_strain, shipped_force);
    if (which == 1)
      time_layout(layouts[1], steps, n, shipped_strain, [&](double* f) {
        avx2 ? force_reverse_avx2(L, S, H.data(), f) : force_reverse(L, S, H.data(), f);
      });
    if (which == 2)
      time_layout(
          layouts[2], steps, n,
          [&](double* e) {
            avx2 ? strains_no_entries_avx2(L, S, u.data(), e)
                 : strains_no_entries(L, S, u.data(), e);
          },
          [&](double* f) {
            avx2 ? force_no_entries_avx2(L, S, H.data(), f) : force_no_entries(L, S, H.data(), f);
          });
  };
  for (int r = 0; r < rounds; ++r)
    for (int k = 0; k < 3; ++k)
      run((r + k) % 3);
  const Layout& base = layouts[0];
  const double emax = max_abs(base.e), fmax = max_abs(base.f);
  int status = 0;
  for (const Layout& lay : layouts) {
    const double de = max_diff(lay.e, base.e) / emax, df = max_diff(lay.f, base.f) / fmax;
    const double total = lay.strain_s + lay.force_s, base_total = base.strain_s + base.force_s;
    std::printf("%-26s strain %6.3f ms  force %6.3f ms  both %6.3f ms/step  %5.2fx  stencil %4.0f "
                "B/particle  (vs shipped: strain %.1e, force %.1e of max)\n",
                lay.name.c_str(), lay.strain_s * 1e3, lay.force_s * 1e3, total * 1e3,
                base_total / total, lay.bytes_per_particle, de, df);
    // The layouts compute one model: the reverse index the very same numbers (the same floats in
    // the same order), A^+ the float rounding of g (relative 2^-24 per gradient, summed over ~13
    // entries: about 1e-6 of a term, and 1e-5 of the maximum is ample; a wrong index or sign
    // gives differences of order 1).
    const double tolerance = &lay == &layouts[1] ? 0.0 : 1e-5;
    if (!(de <= tolerance && df <= tolerance)) status = 1;
  }
  if (status) std::printf("FAILED: a layout disagrees with the shipped one\n");
  return status;
}
