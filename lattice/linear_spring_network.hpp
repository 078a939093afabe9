// The whole central-difference step of a lattice of linear normal springs (every law linear,
// shear form none), on one thread, with no contact, rollers or damping: the classical lattice
// spring model, the configuration bench/lattice_vs_lammps compares with LAMMPS.
//
//   v += kick a,  u += dt v,  f = sum_b (du_b . w_b) w_b  (w_b = sqrt(k_n) n_b, du_b = u_j - u_i;
//   + to i, - to j): the same forces as linear_normal_spring_forces, to round-off.
//
// Why a layout of its own (measured in bench/normal_spring_layouts on the headline lattice):
//  - a particle's u and f share one 64-byte record (u x y z 0 | f x y z 0): a bond's read of
//    u_j and update of f_j touch one cache line, and one 4-wide SIMD load each;
//  - a bond streams 28 bytes (j, w) instead of 48 (i, j, n, l, k_n; measured with the bonds in
//    double, before lattice.hpp's float BondScalar: the fused pass now streams 28 too);
//  - the bonds of a particle (its row) have 1..~15 entries, and the branch at the end of each
//    row mispredicts about once per 6.6 bonds: within blocks of `block` particles the rows are
//    taken in order of length, and each length has its own fully unrolled loop;
//  - the kick and drift of a particle happen in the same pass, just before the first block whose
//    rows read it, so each record is loaded once per step.
// Together 1.5-2.1x the fused 3n pass on the headline lattice; none of them alone gave more
// than 1.25x in the measurements that led here (session notes of issue 3).
// The kernel is written once with GCC vector types and compiled twice, for AVX2 and for the
// library's baseline (x86-64-v2), picked at construction from the CPU; neither uses FMA, so
// both give the same bits (tests/lattice/test_fused_springs.cpp checks it).
#pragma once

#include "lattice/lattice.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace sb::lattice {

class LinearSpringNetwork {
public:
  /// Rows of bonds by first particle, blocks of `block` particles (128: their records and the
  /// rows' j stay in L1/L2 while the block is swept).
  /// `allow_avx2` false takes the baseline kernel on any CPU (tests compare the two).
  explicit LinearSpringNetwork(const Lattice& lattice, int block = 128, bool allow_avx2 = true);

  /// Loads the state (3 values per particle; force = the springs' force at u).
  void load(const double* u, const double* v, const double* force);
  /// One step: v += kick f / m, u += dt v, then f at the new u.
  void step(double kick, double dt);
  /// Writes the state back (3 values per particle).
  void store(double* u, double* v, double* force) const;

  /// f at the current u (overwrites the loaded force).
  void compute_forces();
  std::size_t bytes() const;
  bool avx2() const { return avx2_; }

  /// A run of rows of one length: rows[row0 .. row0 + rows), their bonds from bond0 on.
  struct Segment {
    int length, rows;
    long row0, bond0;
  };
  /// A block of particles: its segments end at segment_end; its rows touch particles < top.
  struct Block {
    long segment_end, top;
  };

private:
  bool avx2_ = false;
  long n_ = 0;
  std::unique_ptr<double[]> storage_; // records (8 per particle) then v (4 per particle)
  double* record_ = nullptr;          // 64-byte aligned
  double* v_ = nullptr;
  std::vector<double> inv_mass_;
  std::vector<int> row_;  // first particle of each row, processing order
  std::vector<int> j_;    // other particle of each bond, processing order
  std::vector<double> w_; // sqrt(k_n) n, 3 per bond (+1 padding for the 4-wide load)
  std::vector<Segment> segments_;
  std::vector<Block> blocks_;
};

} // namespace sb::lattice
