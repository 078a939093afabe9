// How the bond sweep splits its work between threads without write conflicts.
//
// The particles are cut into contiguous ranges, one per thread, balanced by the bonds each owns
// (a bond belongs to the range of its first particle i; i < j). A thread updates the bonds whose
// both ends it owns and adds their forces to both particles directly; a bond whose j lies in a
// later thread's range (a "cross" bond: across the cut of a space-filling order, about n^(2/3) of
// them) waits and is updated after the threads, by one. Every bond is updated once, every sum
// runs in a fixed order: results depend on the thread count at round-off level, never on the
// schedule.
#pragma once

#include "lattice/lattice.hpp"

#include <cstddef>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <vector>

namespace sb::lattice {

/// The calling thread's number in its team, and the team's size (0 and 1 without OpenMP).
inline int omp_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
inline int omp_team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

struct ThreadPartition {
  std::vector<int> first; // thread t owns particles [first[t], first[t+1])
  int threads() const { return static_cast<int>(first.size()) - 1; }
  /// Ranges over `particle_count` particles with about equal numbers of bonds by i.
  static ThreadPartition balanced(const Bonds& bonds, std::size_t particle_count, int threads);
};

/// One bond range's share of a partition: per thread, the segments of bonds whose i it owns
/// (one segment per run of the range sorted by i: bonds are sorted by body, then i), and the
/// cross bonds in storage order.
struct BondSplit {
  struct Segment {
    long begin = 0, end = 0;
    int owned_end = 0; // the thread's particle range ends here: j >= owned_end is a cross bond
  };
  std::vector<std::vector<Segment>> segments; // per thread
  std::vector<int> cross;
  std::vector<int> made_for; // ThreadPartition::first it was made for
  const Bonds* bonds = nullptr;
  std::size_t bond_count = 0; // of `bonds` then

  bool made_for_this(const Bonds& b, const ThreadPartition& part) const {
    return bonds == &b && bond_count == b.size() && made_for == part.first;
  }

  static BondSplit make(const Bonds& bonds, std::size_t begin, std::size_t end,
                        const ThreadPartition& part);
};

} // namespace sb::lattice
