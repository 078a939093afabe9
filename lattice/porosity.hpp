// Porosity (seed Sec. 3.4): a fraction of the particles of the porous bodies is removed at
// random (seeded, reproducible on every platform: a 64-bit Mersenne twister drives a
// Fisher-Yates selection), with their bonds; particles left without any bond go too. The
// porosity achieved is (removed + orphaned) / particles of the porous bodies before removal
// (the seed's definition: excavated particles over the particles of the original model).
#pragma once

#include "lattice/lattice.hpp"

#include <vector>

namespace sb::lattice {

struct PorosityReport {
  double requested = 0;
  double achieved = 0;
  std::size_t eligible = 0; // particles of the porous bodies before removal
  std::size_t removed = 0;  // drawn at random
  std::size_t orphans = 0;  // left without bonds, removed too
};

/// porous_body[b] != 0 marks the bodies that get pores. Throws InputError unless
/// 0 <= porosity < 1.
PorosityReport remove_random_particles(Lattice& lattice, double porosity, long seed,
                                       const std::vector<unsigned char>& porous_body);

} // namespace sb::lattice
