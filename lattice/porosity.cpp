#include "lattice/porosity.hpp"

#include "lattice/lattice_topology.hpp"
#include "workbench/error.hpp"

#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <random>

namespace sb::lattice {

PorosityReport remove_random_particles(Lattice& L, double porosity, long seed,
                                       const std::vector<unsigned char>& porous_body) {
  if (!(porosity >= 0) || !(porosity < 1))
    throw InputError(fmt::format("lattice.porosity = {}: expected 0 <= porosity < 1", porosity));
  PorosityReport r;
  r.requested = porosity;
  std::vector<int> eligible;
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    if (porous_body.at(L.particles.body[p])) eligible.push_back(static_cast<int>(p));
  r.eligible = eligible.size();
  if (porosity == 0 || eligible.empty()) return r;
  const std::size_t count = static_cast<std::size_t>(std::llround(porosity * eligible.size()));
  // Partial Fisher-Yates: the first `count` entries become a uniform random subset. The index is
  // drawn as (64-bit draw) mod range, whose bias (< range / 2^64) is negligible.
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t pick = k + static_cast<std::size_t>(rng() % (eligible.size() - k));
    std::swap(eligible[k], eligible[pick]);
  }
  std::vector<unsigned char> keep(L.particle_count(), 1);
  for (std::size_t k = 0; k < count; ++k)
    keep[eligible[k]] = 0;
  r.removed = count;
  // Orphans: particles whose every bond led to a removed particle.
  const auto& A = L.adjacency;
  for (std::size_t p = 0; p < L.particle_count(); ++p) {
    if (!keep[p]) continue;
    bool bonded = false;
    for (int q = A.row[p]; q < A.row[p + 1] && !bonded; ++q)
      bonded = keep[A.neighbour[q]];
    if (!bonded) {
      keep[p] = 0;
      ++r.orphans;
    }
  }
  keep_particles(L, keep);
  r.achieved = static_cast<double>(r.removed + r.orphans) / static_cast<double>(r.eligible);
  return r;
}

} // namespace sb::lattice
