// The lattice's share of a bridging-domain overlap (coupling/bridging_domain.hpp): its energy and
// inertia scaled by a weight field w (1 where the lattice alone carries the scene, falling to 0
// across the overlap). Each bond's springs k_n and k_s are scaled by w at the bond's midpoint:
// every lattice law's force is k_n (or k_s) times a function of the deformation, and the stored
// energy the same, so the weighted forces are the gradient of the weighted energy for any law.
// Each particle's mass is scaled by the mean weight of its bonds (each bond lumps an equal share
// of the particle's inertia), so that a particle at the overlap's far end keeps a positive mass.
#pragma once

#include "lattice/lattice.hpp"
#include "workbench/geometry/mesh.hpp"

#include <functional>
#include <vector>

namespace sb::lattice {

/// w(reference position) in [0, 1]; returns each bond's weight. Throws std::invalid_argument for a
/// weight outside [0, 1] or a particle all of whose bonds get weight 0 (cut the lattice at the
/// overlap's far end).
std::vector<double> apply_energy_weights(Lattice& lattice,
                                         const std::function<double(const Vec3&)>& weight);

} // namespace sb::lattice
