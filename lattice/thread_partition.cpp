#include "lattice/thread_partition.hpp"

#include <algorithm>

namespace sb::lattice {

ThreadPartition ThreadPartition::balanced(const Bonds& bonds, std::size_t particle_count,
                                          int threads) {
  const int nt = std::max(1, threads);
  std::vector<long> owned(particle_count + 1, 0); // bonds with i < p, after the prefix sum
  for (int i : bonds.i)
    ++owned[i + 1];
  for (std::size_t p = 0; p < particle_count; ++p)
    owned[p + 1] += owned[p];
  ThreadPartition part;
  part.first.push_back(0);
  for (int t = 1; t < nt; ++t) {
    const long target = owned.back() * t / nt;
    const auto p = std::lower_bound(owned.begin(), owned.end(), target) - owned.begin();
    part.first.push_back(std::max(part.first.back(), static_cast<int>(p)));
  }
  part.first.push_back(static_cast<int>(particle_count));
  return part;
}

BondSplit BondSplit::make(const Bonds& B, std::size_t begin, std::size_t end,
                          const ThreadPartition& part) {
  const int nt = part.threads();
  BondSplit s;
  s.segments.resize(nt);
  s.made_for = part.first;
  s.bonds = &B;
  s.bond_count = B.size();
  // Runs of non-decreasing i, each cut at the partition's particle boundaries.
  std::size_t run = begin;
  while (run < end) {
    std::size_t run_end = run + 1;
    while (run_end < end && B.i[run_end] >= B.i[run_end - 1])
      ++run_end;
    const auto i0 = B.i.begin() + run, i1 = B.i.begin() + run_end;
    for (int t = 0; t < nt; ++t) {
      const long b0 = std::lower_bound(i0, i1, part.first[t]) - B.i.begin();
      const long b1 = std::lower_bound(i0, i1, part.first[t + 1]) - B.i.begin();
      if (b1 > b0) s.segments[t].push_back({b0, b1, part.first[t + 1]});
    }
    run = run_end;
  }
  for (int t = 0; t < nt; ++t)
    for (const Segment& seg : s.segments[t])
      for (long b = seg.begin; b < seg.end; ++b)
        if (B.j[b] >= seg.owned_end) s.cross.push_back(static_cast<int>(b));
  std::sort(s.cross.begin(), s.cross.end());
  return s;
}

} // namespace sb::lattice
