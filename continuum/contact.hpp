// Flyer / target contact: node pairs on the impact faces, kinematic (a forward-increment
// Lagrange multiplier, Carpenter et al. 1991).
//
// The flyer's front nodes (boundary faces of the flyer with outward normal +z, the impact
// direction) are paired with the target's facing nodes (boundary faces of the other bodies with
// outward normal -z) at the same (x, y). Each step, after the internal forces, the gap each pair
// would have at t_{n+1} is predicted, g* = g_n + dt (v*_t - v*_f) with v* = v_{n-1/2} + h r / m;
// where g* < 0 the pair gets the compressive force f = -g* mu / (dt h), mu = m_f m_t / (m_f + m_t),
// which closes the gap at t_{n+1} exactly; where g* >= 0 there is no force. So the interface
// carries compression only, never penetrates, and opens as soon as holding it closed would need
// tension (frictionless, no adhesion). It adds no stiffness (the stable dt is the elements').
//
// Energy: a pair that closes is a perfectly inelastic collision of two lumped nodes, which loses
// 1/2 mu v_rel^2 (a share of the impact energy that falls like h); a pair held closed or opening
// does no work. The work of the contact forces is accumulated in the leapfrog's exact discrete
// form, 1/2 dt (v_{n-1/2} + v_{n+1/2}) . f_n, so the energy balance closes to round-off with it.
// A penalty spring was tried first: with a stiff spring the lumped nodes rebounded and the
// interface chattered open during the pulse; a soft one adds interface compliance.
//
// Node pairs need the flyer and target meshes to put nodes at the same (x, y) on the impact faces
// (the extruded meshes of meshes/*.geo do); anything else is refused with a clear error, never
// silently mis-paired.
#pragma once

#include "continuum/dof_nodes.hpp"

#include <deal.II/base/mpi.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <vector>

namespace sb::continuum {

class NodePairContact {
public:
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

  /// `mass`: the lumped mass (compressed, owned entries valid). Collective over `comm`.
  void build(const NodeTable& table, const dealii::Mapping<3>& mapping,
             const dealii::DoFHandler<3>& dof_handler, unsigned int flyer_body, const Vector& mass,
             double h_min, MPI_Comm comm);

  /// The work of this step's contact forces f_n in the leapfrog's discrete form, split as
  /// 1/2 dt v_{n-1/2} . f_n + 1/2 dt v_{n+1/2} . f_n (J, <= 0 in sum).
  struct Work {
    double before = 0, after = 0;
    unsigned int closed = 0; // pairs held closed this step
  };

  /// r += contact forces (owned entries), given u_n, v_{n-1/2}, the residual r without contact,
  /// the step dt and the velocity step h (dt; dt/2 on the first step). Returns their work, the
  /// same on every rank. Collective.
  Work add_forces(const Vector& u, const Vector& v, Vector& r, double dt, double h) const;

  std::size_t n_pairs() const { return pairs_.size(); }
  /// Sum of the pairs' reduced masses, kg: 1/2 (this) v^2 is the energy a uniform impact at v
  /// loses in the node collisions.
  double reduced_mass() const { return reduced_mass_; }

private:
  struct Pair {
    dealii::types::global_dof_index flyer_dof, target_dof; // z components
    double gap0 = 0;                                       // m
    double flyer_mass = 0, target_mass = 0;                // lumped, kg
    bool flyer_owned = false, target_owned = false;
  };
  std::vector<Pair> pairs_; // all pairs, the same list on every rank
  double reduced_mass_ = 0;
  MPI_Comm comm_ = MPI_COMM_SELF;
  mutable std::vector<double> buffer_;
};

} // namespace sb::continuum
