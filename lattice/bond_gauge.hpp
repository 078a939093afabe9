// Numerical stress gauges (seed Eq. 8-9): the normal stress on a disk of a gauge plane from the
// forces of the bonds the plane cuts,
//   sigma = - sum_b sign(n_b . n_A) (F_b . n_A) / A_g,   F_b = f_n n_b + f_s,   A_g = pi r^2,
// reported compression positive (F_b as acting on the bond's first particle is tension
// positive, hence the minus sign).
//
// Plane position: a gauge plane of the shared geometry is usually a mesh interface (gauge 1
// between the marble layers), i.e. it passes through a layer of particles and "cut" is then a
// matter of convention. The gauge therefore averages Eq. 8 over parallel planes within a slab of
// thickness h centred on the gauge plane: bond b counts with the fraction of its extent along
// n_A that lies in the slab, (1/h) |[z_i, z_j] n [-h/2, h/2]|. For a homogeneous stress this is
// exactly the bond-virial stress of the slab; h = 0 gives the literal Eq. 8 with a half-open cut
// (one end at or below the plane, the other strictly above). Bonds count when their midpoint
// lies within the gauge radius of the plane's centre.
//
// Kinds (lattice.gauge): `slab` (the default, above), `plane` (the literal Eq. 8, h = 0) and
// `virial`: the particle virial of the slab, sigma = (1/V) sum over the particles p in the disk's
// cylinder of height h of 1/2 sum over p's bonds of (r_b . n_A)(F_b . n_A), V = the sum of those
// particles' own (nodal) volumes, i.e. each bond with weight (ends inside) / 2 x
// |(x_j - x_i) . n_A| / h over an area V / h. For a homogeneous stress all three
// agree; they differ in which bonds count near the slab's faces.
//
// Force (lattice.gauge_force): `spring` sums each cut bond's own F_b = f_n n_b + f_s (Eq. 8 as
// the seed writes it); `pair` the force the bond's two particles exchange in the equations of
// motion. The two differ with the conservative shear, whose shear force is not f_s on the bond's
// ends but the multi-body sum F_p += sum_k (H_p g_pk - H_k g_kp) over p's stencil
// (force_gather.hpp): entry (i, j) and its reverse make the pair force F_b = f_n n_b + H_i g_ij -
// H_j g_ji on i, and every pair force is equal and opposite, so a plane's `pair` gauge over a disk
// that takes in all its cut bonds is exactly the force one side exerts on the other (a test checks
// it to 1e-12 of the largest particle force). With the paper's shear (f_s applied as a pair) and
// without shear springs the two are the same.
#pragma once

#include "lattice/bond_group.hpp"
#include "lattice/lattice.hpp"
#include "workbench/geometry/mesh.hpp"

#include <string>
#include <vector>

namespace sb::lattice {

struct GaugeDefinition {
  std::string name;
  Vec3 center{0, 0, 0};
  Vec3 normal{0, 0, 1};
  double radius = 0; // m
};

// GaugeKind (lattice.gauge, lattice_settings.hpp): slab, plane or virial.

class BondGauges {
public:
  /// Throws InputError for a gauge with radius <= 0 or that cuts no bond. `bond_weight`: the
  /// energy weight of each bond where the lattice shares a coupling's overlap
  /// (energy_weights.hpp; empty: none). A weighted bond's force is that weight times the
  /// material's, so the gauge divides it out: it reads the material's stress, which the lattice
  /// and the continuum share across the overlap; bonds of weight 0 carry nothing and are skipped.
  /// `pair` with bond weights throws InputError (H mixes the weights of every bond at a particle,
  /// so no one weight divides it out; a case with [coupling] is refused before, scene_checks.cpp).
  BondGauges(const Lattice& lattice, const std::vector<GaugeDefinition>& gauges, double slab,
             GaugeKind kind = GaugeKind::slab, const std::vector<double>& bond_weight = {},
             GaugeForce force = GaugeForce::spring);

  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t bonds_cut(std::size_t g) const { return row_[g + 1] - row_[g]; }
  /// The bonds the gauges read (of every gauge, a bond once per gauge that cuts it).
  const std::vector<int>& bonds() const { return bond_; }

  /// Gauge stresses (Pa, compression positive) for the current bond forces. `hstress`: H of the
  /// same force evaluation (6 per particle, Solver::hstress()), read by `pair` where it is not
  /// null (null: no conservative shear, and the pair force is the spring's).
  void evaluate(const Lattice& lattice, const BondForces& forces, std::vector<double>& out,
                const double* hstress = nullptr) const;
  /// The force evaluate() reads with this `hstress`: `pair` only where it was asked for and there
  /// is a conservative shear (a stencil and H), else `spring` (the same force there). The summary
  /// reports this, not the asked value.
  GaugeForce force_read(const double* hstress) const {
    return hstress != nullptr && !entry_.empty() ? GaugeForce::pair : GaugeForce::spring;
  }

private:
  std::vector<std::string> names_;
  std::vector<double> normal_; // 3 per gauge
  std::vector<double> area_;
  std::vector<std::size_t> row_;
  std::vector<int> bond_;
  std::vector<int> entry_;     // `pair`: each gauge bond's adjacency entry (i -> j); else empty
  std::vector<double> weight_; // sign(n_b . n_A) x slab fraction
};

} // namespace sb::lattice
