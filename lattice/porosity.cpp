#include "lattice/porosity.hpp"

#include "lattice/lattice_topology.hpp"
#include "lattice/local_stiffness.hpp"
#include "workbench/base/error.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <map>
#include <random>

namespace sb::lattice {
namespace {

// Does kept particle p have at least kMinBonds kept bonds spanning 3D?
bool held_in_3d(const Lattice& L, const std::vector<unsigned char>& keep, std::size_t p) {
  const auto& A = L.adjacency;
  const double* x = &L.particles.position[3 * p];
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  int count = 0;
  for (int q = A.row[p]; q < A.row[p + 1]; ++q) {
    const int j = A.neighbour[q];
    if (!keep[j]) continue;
    Eigen::Vector3d n(L.particles.position[3 * j] - x[0], L.particles.position[3 * j + 1] - x[1],
                      L.particles.position[3 * j + 2] - x[2]);
    n.normalize();
    m += n * n.transpose();
    ++count;
  }
  if (count < kMinBonds) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m / count, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()[0] >= kMinBondSpan;
}

// Removes the porous bodies' mechanisms until none is left (a removal can make its neighbours one);
// returns how many.
std::size_t remove_mechanisms(const Lattice& L, const std::vector<unsigned char>& porous_body,
                              std::vector<unsigned char>& keep) {
  std::size_t removed = 0;
  std::vector<int> check;
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    if (keep[p]) check.push_back(static_cast<int>(p));
  while (!check.empty()) {
    std::vector<int> next;
    for (int p : check) {
      if (!keep[p] || !porous_body[L.particles.body[p]] || held_in_3d(L, keep, p)) continue;
      keep[p] = 0;
      ++removed;
      for (int q = L.adjacency.row[p]; q < L.adjacency.row[p + 1]; ++q)
        if (keep[L.adjacency.neighbour[q]]) next.push_back(L.adjacency.neighbour[q]);
    }
    check.swap(next);
  }
  return removed;
}

// Removes, until none is left, the particle that dominates the negative mode of each patch
// (a particle and its kept neighbours, the rest held) whose stiffness is indefinite; only bodies
// with negative shear springs (nu > 0.25) can have one, and only those are looked at. Returns
// how many.
std::size_t remove_indefinite_patches(const Lattice& L,
                                      const std::vector<unsigned char>& porous_body,
                                      std::vector<unsigned char>& keep, int threads) {
  std::vector<unsigned char> negative_shear(porous_body.size(), 0);
  for (std::size_t b = 0; b < L.bonds.size(); ++b)
    if (L.bonds.ks[b] < 0) negative_shear[L.bonds.body[b]] = 1;
  const auto looked_at = [&](int p) {
    const int body = L.particles.body[p];
    return keep[p] && porous_body[body] && negative_shear[body];
  };
  // Patches are centred on the particles the pores thinned (kept bonds at most kThinnedBonds):
  // a mode needs a particle that its bonds cannot hold, and that particle's own patch holds it.
  const auto centre = [&](int p) {
    if (!looked_at(p)) return false;
    int bonds = 0;
    for (int q = L.adjacency.row[p]; q < L.adjacency.row[p + 1]; ++q)
      bonds += keep[L.adjacency.neighbour[q]];
    return bonds <= kThinnedBonds;
  };
  std::vector<int> candidates, check;
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    if (centre(static_cast<int>(p))) candidates.push_back(static_cast<int>(p));
  // The first look at every candidate reads keep[] only: in parallel. Those found indefinite are
  // then taken one by one (a removal changes its neighbours' patches).
  std::vector<unsigned char> definite(candidates.size(), 0);
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 256)
  for (long c = 0; c < static_cast<long>(candidates.size()); ++c)
    definite[c] = patch_stiffness(L, keep, candidates[c], kPatchMargin).definite;
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (!definite[c]) check.push_back(candidates[c]);
  std::size_t removed = 0;
  std::vector<int> next;
  while (!check.empty()) {
    next.clear();
    for (const int p : check) {
      if (!centre(p)) continue;
      const PatchStiffness k = patch_stiffness(L, keep, p, kPatchMargin);
      if (k.definite) continue;
      const int x = looked_at(k.dominant) ? k.dominant : p;
      keep[x] = 0;
      ++removed;
      // Every patch that held x changes: its neighbours' and their neighbours'.
      for (int q = L.adjacency.row[x]; q < L.adjacency.row[x + 1]; ++q) {
        const int r = L.adjacency.neighbour[q];
        next.push_back(r);
        for (int t = L.adjacency.row[r]; t < L.adjacency.row[r + 1]; ++t)
          next.push_back(L.adjacency.neighbour[t]);
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    check.swap(next);
  }
  return removed;
}

// Within each bonded body of the lattice before the pores (its components), keeps only the
// largest connected part of what is left; returns the particles removed, `clusters` the parts.
std::size_t remove_detached_clusters(const Lattice& L, std::vector<unsigned char>& keep,
                                     std::size_t& clusters) {
  const std::size_t n = L.particle_count();
  std::vector<int> part(n, -1), size, owner; // part of each kept particle; its size; component
  for (std::size_t s = 0; s < n; ++s) {
    if (!keep[s] || part[s] >= 0) continue;
    const int id = static_cast<int>(size.size());
    size.push_back(0);
    owner.push_back(L.particles.component[s]);
    std::vector<int> stack{static_cast<int>(s)};
    part[s] = id;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      ++size[id];
      for (int q = L.adjacency.row[p]; q < L.adjacency.row[p + 1]; ++q) {
        const int j = L.adjacency.neighbour[q];
        if (keep[j] && part[j] < 0) {
          part[j] = id;
          stack.push_back(j);
        }
      }
    }
  }
  std::map<int, int> largest; // original component -> its largest part
  for (int id = 0; id < static_cast<int>(size.size()); ++id) {
    auto it = largest.find(owner[id]);
    if (it == largest.end() || size[id] > size[it->second]) largest[owner[id]] = id;
  }
  std::size_t removed = 0;
  clusters = size.size() - largest.size();
  for (std::size_t p = 0; p < n; ++p)
    if (keep[p] && largest.at(owner[part[p]]) != part[p]) {
      keep[p] = 0;
      ++removed;
    }
  return removed;
}

} // namespace

PorosityReport remove_random_particles(Lattice& L, double porosity, long seed,
                                       const std::vector<unsigned char>& porous_body, int threads) {
  if (!(porosity >= 0) || !(porosity < 1))
    throw InputError(fmt::format("lattice.porosity = {}: expected 0 <= porosity < 1", porosity));
  PorosityReport r;
  r.requested = porosity;
  std::vector<int> eligible;
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    if (porous_body.at(L.particles.body[p])) eligible.push_back(static_cast<int>(p));
  r.eligible = eligible.size();
  if (porosity == 0 || eligible.empty()) return r;
  const std::size_t target = static_cast<std::size_t>(std::llround(porosity * eligible.size()));
  // A full Fisher-Yates shuffle (seeded); the pores are a prefix of it. The index is drawn as
  // (64-bit draw) mod range, whose bias (< range / 2^64) is negligible.
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  for (std::size_t k = 0; k + 1 < eligible.size(); ++k) {
    const std::size_t pick = k + static_cast<std::size_t>(rng() % (eligible.size() - k));
    std::swap(eligible[k], eligible[pick]);
  }
  // The mechanisms and clusters go with the pores, so fewer are drawn until everything removed
  // is the requested share (a few passes; each prefix contains the last one's pores).
  std::vector<unsigned char> keep;
  std::size_t count = target;
  for (int pass = 0; pass < 8; ++pass) {
    keep.assign(L.particle_count(), 1);
    for (std::size_t k = 0; k < count; ++k)
      keep[eligible[k]] = 0;
    r.removed = count;
    r.indefinite = 0;
    // Geometric mechanisms and indefinite patches, until neither pass finds one (a removal by
    // one can make one for the other).
    r.mechanisms = 0;
    for (std::size_t found = 1; found > 0;) {
      found = remove_mechanisms(L, porous_body, keep);
      r.mechanisms += found;
      const std::size_t indefinite = remove_indefinite_patches(L, porous_body, keep, threads);
      r.indefinite += indefinite;
      found += indefinite;
    }
    r.detached = remove_detached_clusters(L, keep, r.clusters);
    // (Removing a detached cluster takes whole neighbourhoods and leaves no new mechanism.)
    const std::size_t total = r.removed + r.mechanisms + r.indefinite + r.detached;
    // Each drawn particle took total / count with it: draw target / that many next (a secant
    // step; missing by the difference alone converged slowly where the screening removes many).
    const std::size_t next =
        total == 0 ? count
                   : static_cast<std::size_t>(
                         std::llround(static_cast<double>(count) * static_cast<double>(target) /
                                      static_cast<double>(total)));
    if (next == count) break;
    count = next;
  }
  keep_particles(L, keep, threads);
  r.achieved = static_cast<double>(r.removed + r.mechanisms + r.indefinite + r.detached) /
               static_cast<double>(r.eligible);
  return r;
}

} // namespace sb::lattice
