// 4-wide double vectors (GCC vector types) for the kernels that are compiled twice, once for AVX2
// and once for the library's baseline (x86-64-v2, where a 4-wide operation is a pair of SSE2
// ones), and picked at run time from the CPU (cpu_has_avx2()). Neither build contracts a multiply
// and an add to FMA, and a lane computes what the scalar expression would, in the same order:
// both builds give the scalar code's bits (tests compare them).
//
// Everything here is inlined into its caller's entry points; the vectors are passed by value only
// between inlined helpers, so the ABI note GCC gives for 32-byte vector arguments does not apply.
#pragma once

#include <cstring>

#pragma GCC diagnostic ignored "-Wpsabi"

#define SB_INLINE inline __attribute__((always_inline))

namespace sb::lattice {

using v4d = double __attribute__((vector_size(32)));
using v4l = long __attribute__((vector_size(32)));

SB_INLINE v4d load4(const double* p) {
  v4d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
SB_INLINE void store4(double* p, v4d v) {
  std::memcpy(p, &v, sizeof v);
}
/// (p[0], p[1], p[2], 0): a 3-vector that reads nothing beyond p[2].
SB_INLINE v4d load3(const double* p) {
  return v4d{p[0], p[1], p[2], 0.0};
}
/// (p[0], p[1], p[2], 0) from a record of 4 floats (a bond's n and l, lattice.hpp): one 4-wide
/// load and widening, each value exact in double; reads p[3] and drops it.
SB_INLINE v4d load3_of4(const float* p) {
  using v4f = float __attribute__((vector_size(16)));
  v4f f;
  std::memcpy(&f, p, sizeof f);
  const v4d d = __builtin_convertvector(f, v4d);
  return __builtin_shuffle(d, v4d{0.0, 0.0, 0.0, 0.0}, v4l{0, 1, 2, 4});
}
SB_INLINE v4d splat(double x) {
  return v4d{x, x, x, x};
}

/// a . b over lanes 0-2 as (a0 b0 + a1 b1) + a2 b2, the order of the scalar expression.
SB_INLINE double dot3(v4d a, v4d b) {
  const v4d p = a * b;
  return (p[0] + p[1]) + p[2];
}

/// The columns of a symmetric tensor stored as (xx yy zz yz xz xy): T g = c0 g_x + c1 g_y + c2 g_z
/// (lane 3 zero).
SB_INLINE void sym_columns(const double* t, v4d& c0, v4d& c1, v4d& c2) {
  c0 = v4d{t[0], t[5], t[4], 0.0};
  c1 = v4d{t[5], t[1], t[3], 0.0};
  c2 = v4d{t[4], t[3], t[2], 0.0};
}

/// sym(G) stored as (xx yy zz yz xz xy), for G given by its columns (G_ab = C_b[a]).
SB_INLINE void store_sym(double* e, v4d C0, v4d C1, v4d C2) {
  e[0] = C0[0];
  e[1] = C1[1];
  e[2] = C2[2];
  e[3] = 0.5 * (C2[1] + C1[2]);
  e[4] = 0.5 * (C2[0] + C0[2]);
  e[5] = 0.5 * (C1[0] + C0[1]);
}

/// True when the CPU runs AVX2 (asked once) and the baseline is not forced.
bool cpu_has_avx2();
/// Makes every kernel take its baseline build from here on (tests compare the two; not thread
/// safe: call it between runs).
void force_baseline_kernels(bool on);

} // namespace sb::lattice
