// The lattice of the DLSM (Distinct Lattice Spring Model, seed paper Sec. 2.2) as plain data:
// particles (mesh nodes), bonds (mesh edges) and the least-squares strain stencils of the
// multi-body shear spring. Kernels (strain_sweep, bond_group, force_gather, ...) read these
// arrays; nothing here knows about time stepping or constitutive laws.
//
// Layout: structure of arrays. Every per-particle field is its own array; 3-vectors are stored
// interleaved (x0 y0 z0 x1 y1 z1 ...), symmetric tensors as 6 values (xx yy zz yz xz xy).
// Particles are numbered along a space-filling curve (neighbours in space are neighbours in
// memory); bonds are (i < j) sorted by their governing body (one law group each), then by i, j.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace sb::lattice {

struct Particles {
  std::vector<double> position;          // reference position X, 3 per particle, m
  std::vector<double> mass;              // rho x nodal share (1/4) of the adjacent tet volumes, kg
  std::vector<double> volume;            // nodal share of the adjacent tet volumes, m^3
  std::vector<int> body;                 // governing body (largest share of the nodal volume)
  std::vector<int> component;            // connected component of the bond graph (contact groups)
  std::vector<int> mesh_node;            // the mesh node it was made from
  std::vector<unsigned char> on_surface; // 1 on a boundary face of the tet mesh

  std::size_t size() const { return mass.size(); }
};

/// The bond from particle i to j in double from reference positions X (3 per particle): d = X_j -
/// X_i and l = |d|; the stored n and l are d / l and l rounded to BondScalar.
struct ReferenceBond {
  std::array<double, 3> d;
  double l;
};
inline ReferenceBond reference_bond(const std::vector<double>& X, int i, int j) {
  ReferenceBond r{};
  double l2 = 0;
  for (int c = 0; c < 3; ++c) {
    r.d[c] = X[3 * j + c] - X[3 * i + c];
    l2 += r.d[c] * r.d[c];
  }
  r.l = std::sqrt(l2);
  return r;
}

/// The bonds' geometry and stiffnesses are stored in single precision and every sum over them is
/// taken in double (the kernels widen each value as they load it): a bond (i, j, body, n, l, k_n,
/// k_s) takes 36 B instead of 60, and the bond sweep streams as much less. The model is the one
/// these values define (a force and its energy use the same n, l, k_n, k_s); |n| = 1 to ~1e-7.
/// Not a switch: vec4.hpp's load3_of4 and test_single_precision_bonds.cpp assume float.
using BondScalar = float;

struct Bonds {
  std::vector<int> i, j;            // particles, i < j
  std::vector<BondScalar> geometry; // per bond n (unit vector from i to j, reference), length l, m
  std::vector<BondScalar> kn, ks;   // normal and shear spring stiffness (Eq. 5-6), N/m
  std::vector<int> body;            // body whose law governs the bond
  // lattice.thresholds = "equalized": per bond the factor on its normal thresholds
  // (threshold_equalization.hpp); empty otherwise (every factor 1).
  std::vector<float> threshold_factor;

  std::size_t size() const { return i.size(); }
  /// n of bond b, widened to double.
  std::array<double, 3> normal(std::size_t b) const {
    const BondScalar* g = &geometry[4 * b];
    return {g[0], g[1], g[2]};
  }
  double length(std::size_t b) const { return geometry[4 * b + 3]; }
};

/// The CSR sweeps fetch a neighbour's data this many entries ahead (neighbours are near in space,
/// not always in memory: a space-filling curve jumps).
constexpr int kNeighbourPrefetch = 8;

/// Bonded neighbours of every particle in CSR form (each bond appears twice, once per end).
struct Adjacency {
  std::vector<int> row;       // entries of particle p: row[p] .. row[p+1]-1
  std::vector<int> neighbour; // the other particle (each row sorted by it)
  std::vector<int> bond;      // bond index
};

/// Least-squares local strain of each particle (multi-body shear spring, Eq. 3):
///   eps_p = sym sum_k (u_k - u_p) (x) g_pk,  g_pk = A_p^-1 d_pk,  A_p = sum_k d_pk (x) d_pk,
/// with d_pk = X_k - X_p over the bonded neighbours. g is stored per adjacency entry.
/// A particle whose neighbours do not span 3D (fewer than three, or coplanar / collinear) gets
/// the pseudo-inverse of A_p: its strain is the least-squares strain within the span of its
/// neighbours and zero across it. Those particles are listed, never turned into NaN.
/// Stored in single precision: it halves the memory traffic of the two stencil sweeps, and since
/// the strain and the force use the very same numbers the shear force stays the exact gradient of
/// its energy (the model is the one these g define; sum_k d_pk (x) g_pk = I to ~1e-7).
using StencilScalar = float;

struct StrainStencil {
  std::vector<StencilScalar> grad;         // g_pk, 3 per adjacency entry, 1/m
  std::vector<StencilScalar> grad_reverse; // g_kp at entry (p -> k), i.e. grad of entry (k -> p)
  std::vector<double> grad_sum;            // sum_k g_pk, 3 per particle (constant: reference)
  std::vector<int> rank_deficient;         // particles that got a pseudo-inverse
  double min_eigen_ratio = 1.0;            // smallest lambda_min / lambda_max of A_p over particles
};

/// A boundary triangle of the tet mesh (a face of exactly one tet), for contact.
struct BoundaryFaces {
  std::vector<int> vertex;    // 3 particles per face, ordered so (b - a) x (c - a) is outward
  std::vector<double> normal; // outward unit normal in the reference configuration, 3 per face
  std::size_t size() const { return vertex.size() / 3; }
};

/// Bonds governed by one body: a contiguous range, processed by that body's law.
struct BondGroupRange {
  int body = 0;
  std::size_t begin = 0, end = 0;
};

struct Lattice {
  std::vector<std::string> body_names; // same order as Particles::body / Bonds::body
  Particles particles;
  Bonds bonds;
  Adjacency adjacency;
  StrainStencil stencil;
  BoundaryFaces boundary;
  std::vector<BondGroupRange> groups;

  std::size_t particle_count() const { return particles.size(); }
  std::size_t bond_count() const { return bonds.size(); }
  double mean_bond_length() const;
  /// Mean over the bonded particles of the distance to the nearest bonded neighbour, m (the
  /// Delaunay lattice bonds every particle to its nearest neighbour).
  double mean_nearest_spacing() const;
};

} // namespace sb::lattice
