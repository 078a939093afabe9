// Space-filling-curve ordering of points (Morton / Z-order), so that particles close in space
// are close in memory and the bond kernels stream through the caches.
#pragma once

#include <vector>

namespace sb::lattice {

/// The permutation that sorts `xyz` (3 per point) along the Morton curve of their bounding box:
/// order[new_index] = old_index. Ties (equal codes) keep their input order.
std::vector<int> morton_order(const std::vector<double>& xyz);

} // namespace sb::lattice
