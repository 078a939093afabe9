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
  BondGauges(const Lattice& lattice, const std::vector<GaugeDefinition>& gauges, double slab,
             GaugeKind kind = GaugeKind::slab, const std::vector<double>& bond_weight = {});

  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t bonds_cut(std::size_t g) const { return row_[g + 1] - row_[g]; }
  /// The bonds the gauges read (of every gauge, a bond once per gauge that cuts it).
  const std::vector<int>& bonds() const { return bond_; }

  /// Gauge stresses (Pa, compression positive) for the current bond forces.
  void evaluate(const Lattice& lattice, const BondForces& forces, std::vector<double>& out) const;

private:
  std::vector<std::string> names_;
  std::vector<double> normal_; // 3 per gauge
  std::vector<double> area_;
  std::vector<std::size_t> row_;
  std::vector<int> bond_;
  std::vector<double> weight_; // sign(n_b . n_A) x slab fraction
};

} // namespace sb::lattice
