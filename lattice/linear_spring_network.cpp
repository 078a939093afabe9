#include "lattice/linear_spring_network.hpp"

#include "lattice/vec4.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <numeric>
#include <stdexcept>

namespace sb::lattice {

namespace {

// Everything below is inlined into the two entry points (AVX2 and baseline), so both are
// compiled from one source (lattice/vec4.hpp).

// du.w in every lane.
SB_INLINE v4d dot_all(v4d p) {
  p += __builtin_shuffle(p, v4l{2, 3, 0, 1});
  return p + __builtin_shuffle(p, v4l{1, 0, 3, 2});
}

// One bond of row i: returns its force on i and takes it from f_j (record offset 4).
// The 4-wide load of w takes the next bond's w_x into lane 3; u's lane 3 is 0, so the dot
// product is exact, and the force's lane 3 (junk) lands in f's lane 3, which the kick ignores.
SB_INLINE v4d bond_force(double* record, const double* w, int j, v4d ui) {
  double* rj = record + 8 * static_cast<long>(j);
  const v4d wb = load4(w);
  const v4d F = dot_all((load4(rj) - ui) * wb) * wb;
  store4(rj + 4, load4(rj + 4) - F);
  return F;
}

// Rows of exactly L bonds (L > 0), or of `length` bonds when L == 0.
template <int L>
SB_INLINE void rows_of_length(double* record, const int* row, const int* j, const double* w,
                              int rows, int length) {
  const int len = L > 0 ? L : length;
  for (int r = 0; r < rows; ++r, j += len, w += 3 * len) {
    double* ri = record + 8 * static_cast<long>(row[r]);
    const v4d ui = load4(ri);
    v4d Fi = {0, 0, 0, 0};
    if constexpr (L > 0) {
#pragma GCC unroll 16
      for (int k = 0; k < L; ++k)
        Fi += bond_force(record, w + 3 * k, j[k], ui);
    } else {
      for (int k = 0; k < len; ++k)
        Fi += bond_force(record, w + 3 * k, j[k], ui);
    }
    store4(ri + 4, load4(ri + 4) + Fi);
  }
}

constexpr int unrolled = 12; // longest row with its own loop (longer rows: one generic loop)

template <int... Ls>
SB_INLINE void dispatch(double* record, const LinearSpringNetwork::Segment& s, const int* row,
                        const int* j, const double* w, std::integer_sequence<int, Ls...>) {
  const int* rw = row + s.row0;
  const int* jj = j + s.bond0;
  const double* ww = w + 3 * s.bond0;
  bool done = ((s.length == Ls + 1 ? (rows_of_length<Ls + 1>(record, rw, jj, ww, s.rows, 0), true)
                                   : false) ||
               ...);
  if (!done) rows_of_length<0>(record, rw, jj, ww, s.rows, s.length);
}

SB_INLINE void kick_drift(double* record, double* v, const double* inv_mass, long p0, long p1,
                          double kick, double dt) {
  const v4d zero = {0, 0, 0, 0};
  const v4l xyz = {-1, -1, -1, 0}; // f's lane 3 holds junk (see bond_force): u, v keep 0 there
  for (long p = p0; p < p1; ++p) {
    double* r = record + 8 * p;
    const v4d f = reinterpret_cast<v4d>(reinterpret_cast<v4l>(load4(r + 4)) & xyz);
    const v4d vp = load4(v + 4 * p) + (kick * inv_mass[p]) * f;
    store4(v + 4 * p, vp);
    store4(r, load4(r) + dt * vp);
    store4(r + 4, zero); // the forces at the new u accumulate from zero
  }
}

// One step in one pass over the blocks. Before a block's rows run, every particle up to the
// block's `top` (one past the largest particle its rows touch) is kicked and drifted: its force
// of the last step is complete by then (that pass has ended), and no row run so far has touched
// it this step. With kick == 0 and dt == 0 it only recomputes the forces.
struct Arrays {
  double* record;
  double* v;
  const double* inv_mass;
  long n;
  const LinearSpringNetwork::Block* blocks;
  std::size_t block_count;
  const LinearSpringNetwork::Segment* segments;
  const int* row;
  const int* j;
  const double* w;
};

SB_INLINE void step_blocks(const Arrays& A, double kick, double dt) {
  long front = 0, s = 0;
  for (std::size_t b = 0; b < A.block_count; ++b) {
    if (A.blocks[b].top > front) {
      kick_drift(A.record, A.v, A.inv_mass, front, A.blocks[b].top, kick, dt);
      front = A.blocks[b].top;
    }
    for (; s < A.blocks[b].segment_end; ++s)
      dispatch(A.record, A.segments[s], A.row, A.j, A.w,
               std::make_integer_sequence<int, unrolled>{});
  }
  kick_drift(A.record, A.v, A.inv_mass, front, A.n, kick, dt);
}

// The two entry points: 4-wide operations as 256-bit AVX2 instructions, or as pairs of SSE2
// ones. Neither contracts to FMA, so both give the same bits.
__attribute__((target("avx2"))) void step_blocks_avx2(const Arrays& A, double kick, double dt) {
  step_blocks(A, kick, dt);
}
void step_blocks_baseline(const Arrays& A, double kick, double dt) {
  step_blocks(A, kick, dt);
}

} // namespace

LinearSpringNetwork::LinearSpringNetwork(const Lattice& L, int block, bool allow_avx2)
    : avx2_(allow_avx2 && cpu_has_avx2()) {
  if (block < 1)
    throw std::invalid_argument(
        fmt::format("LinearSpringNetwork: block = {}, expected >= 1", block));
  n_ = static_cast<long>(L.particle_count());
  const long nb = static_cast<long>(L.bond_count());
  storage_.reset(new double[12 * n_ + 8]());
  const auto base = reinterpret_cast<std::uintptr_t>(storage_.get());
  record_ = storage_.get() + ((64 - base % 64) % 64) / sizeof(double);
  v_ = record_ + 8 * n_;
  inv_mass_.resize(n_);
  for (long p = 0; p < n_; ++p)
    inv_mass_[p] = 1.0 / L.particles.mass[p];

  // Bonds by first particle (counting sort, stable: storage order within a row).
  std::vector<long> start(n_ + 1, 0);
  for (long b = 0; b < nb; ++b)
    ++start[L.bonds.i[b] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<long> by_row(nb), next(start.begin(), start.end() - 1);
  for (long b = 0; b < nb; ++b)
    by_row[next[L.bonds.i[b]]++] = b;

  // Blocks of `block` particles; in each, the rows with bonds by length.
  j_.reserve(nb);
  w_.reserve(3 * nb + 1);
  std::vector<int> rows;
  for (long b0 = 0; b0 < n_; b0 += block) {
    rows.clear();
    for (long i = b0; i < std::min(n_, b0 + block); ++i)
      if (start[i + 1] > start[i]) rows.push_back(static_cast<int>(i));
    const auto length = [&](int i) { return static_cast<int>(start[i + 1] - start[i]); };
    std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) { return length(a) < length(b); });
    long top = std::min(n_, b0 + block);
    const std::size_t first = segments_.size(); // a block's segments are its own
    for (int i : rows) {
      if (segments_.size() == first || segments_.back().length != length(i))
        segments_.push_back(
            {length(i), 0, static_cast<long>(row_.size()), static_cast<long>(j_.size())});
      ++segments_.back().rows;
      row_.push_back(i);
      for (long q = start[i]; q < start[i + 1]; ++q) {
        const long b = by_row[q];
        j_.push_back(L.bonds.j[b]);
        top = std::max<long>(top, L.bonds.j[b] + 1);
        const double s = std::sqrt(static_cast<double>(L.bonds.kn[b]));
        for (int a = 0; a < 3; ++a)
          w_.push_back(s * L.bonds.geometry[4 * b + a]);
      }
    }
    // Fronts only move forward: a block's top is at least the previous one's.
    blocks_.push_back({static_cast<long>(segments_.size()),
                       std::max(top, blocks_.empty() ? 0L : blocks_.back().top)});
  }
  w_.push_back(0.0);
}

void LinearSpringNetwork::load(const double* u, const double* v, const double* force) {
  for (long p = 0; p < n_; ++p)
    for (int a = 0; a < 3; ++a) {
      record_[8 * p + a] = u[3 * p + a];
      record_[8 * p + 4 + a] = force[3 * p + a];
      v_[4 * p + a] = v[3 * p + a];
    }
}

void LinearSpringNetwork::store(double* u, double* v, double* force) const {
  for (long p = 0; p < n_; ++p)
    for (int a = 0; a < 3; ++a) {
      u[3 * p + a] = record_[8 * p + a];
      force[3 * p + a] = record_[8 * p + 4 + a];
      v[3 * p + a] = v_[4 * p + a];
    }
}

void LinearSpringNetwork::compute_forces() {
  step(0.0, 0.0);
}

void LinearSpringNetwork::step(double kick, double dt) {
  const Arrays A{
      record_,          v_,          inv_mass_.data(), n_,       blocks_.data(), blocks_.size(),
      segments_.data(), row_.data(), j_.data(),        w_.data()};
  (avx2_ ? step_blocks_avx2 : step_blocks_baseline)(A, kick, dt);
}

std::size_t LinearSpringNetwork::bytes() const {
  return (12 * n_ + 8) * sizeof(double) + inv_mass_.capacity() * sizeof(double) +
         (row_.capacity() + j_.capacity()) * sizeof(int) + w_.capacity() * sizeof(double) +
         segments_.capacity() * sizeof(Segment) + blocks_.capacity() * sizeof(Block);
}

} // namespace sb::lattice
