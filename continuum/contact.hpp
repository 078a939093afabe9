// Flyer / target contact: flyer front nodes against the target's facing surface, kinematic (a
// forward-increment Lagrange multiplier per node, Carpenter et al. 1991).
//
// Each flyer front node (boundary faces of the flyer with outward normal +z, the impact direction)
// is tied to the point of the target's facing surface (boundary faces of the other bodies with
// outward normal -z) at its (x, y): the face that contains it is found by a search over the faces'
// bounding boxes, and the point's weights w_k are the target cell's shape functions there (any
// degree, any mesh on either side). Each step, after the internal forces, the gap each constraint
// would have at t_{n+1} is predicted, g* = g_n + dt (sum_k w_k v*_k - v*_f) with
// v* = v_{n-1/2} + h r / m; a constraint with g* < 0 gets the compressive multiplier lambda
// (the flyer node -lambda, target node k +w_k lambda) that closes it at t_{n+1} exactly. Where
// constraints share target nodes they are solved together by projected Gauss-Seidel (lambda >= 0);
// where the meshes match node for node (the extruded meshes of meshes/*.geo at equal diameters)
// every constraint has one target node of weight 1, they are independent and one sweep is exact.
// So the interface carries compression only, never penetrates, and opens as soon as holding it
// closed would need tension (frictionless, no adhesion). It adds no stiffness (the stable dt is
// the elements'). A flyer node with no target face in front of it (a flyer wider than the
// specimen) is free.
//
// Energy: a constraint that closes is a perfectly inelastic collision of lumped masses, which
// loses 1/2 mu v_rel^2 (a share of the impact energy that falls like h); one held closed or
// opening does no work. The work of the contact forces is accumulated in the leapfrog's exact
// discrete form, 1/2 dt (v_{n-1/2} + v_{n+1/2}) . f_n, so the energy balance closes with it.
// A penalty spring was tried first: with a stiff spring the lumped nodes rebounded and the
// interface chattered open during the pulse; a soft one adds interface compliance.
#pragma once

#include "continuum/dof_nodes.hpp"

#include <deal.II/base/mpi.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <vector>

namespace sb::continuum {

class SurfaceContact {
public:
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

  /// `mass`: the lumped mass (compressed, owned entries valid, ghosts of the locally owned
  /// cells' DoFs in its partitioner). Collective over `comm`.
  void build(const NodeTable& table, const dealii::Mapping<3>& mapping,
             const dealii::DoFHandler<3>& dof_handler, unsigned int flyer_body, const Vector& mass,
             double h_min, MPI_Comm comm);

  /// The work of this step's contact forces f_n in the leapfrog's discrete form, split as
  /// 1/2 dt v_{n-1/2} . f_n + 1/2 dt v_{n+1/2} . f_n (J, <= 0 in sum).
  struct Work {
    double before = 0, after = 0;
    unsigned int closed = 0; // constraints held closed this step
  };

  /// r += contact forces (owned entries), given u_n, v_{n-1/2}, the residual r without contact,
  /// the step dt and the velocity step h (dt; dt/2 on the first step). Returns their work, the
  /// same on every rank. Collective.
  Work add_forces(const Vector& u, const Vector& v, Vector& r, double dt, double h) const;

  std::size_t n_pairs() const { return constraints_.size(); }
  /// Flyer front nodes with no target face in front of them (free).
  std::size_t n_free_flyer_nodes() const { return free_flyer_nodes_; }
  /// Largest number of target nodes one constraint ties (1: the meshes match node for node).
  std::size_t max_target_nodes() const { return max_target_nodes_; }
  /// The total contact force on the flyer from the last add_forces, N (sum of the multipliers,
  /// against the impact direction +z; the same on every rank).
  double flyer_force() const;
  /// Area of the flyer's front faces (outward normal +z), m^2.
  double flyer_face_area() const { return flyer_face_area_; }
  /// Sum of the constraints' effective masses 1 / (1/m_f + sum_k w_k^2 / m_k), kg: 1/2 (this) v^2
  /// is the energy a uniform impact at v loses in the node collisions (matching meshes).
  double reduced_mass() const { return reduced_mass_; }

  struct Target {
    unsigned int node = 0; // index into nodes_
    double weight = 0;
  };
  struct Constraint {
    unsigned int flyer = 0;  // index into nodes_
    double gap0 = 0;         // m
    double inverse_mass = 0; // 1/m_f + sum_k w_k^2 / m_k
    std::vector<Target> targets;
  };
  struct Node {
    dealii::types::global_dof_index dof = 0; // z component
    double mass = 0;
    bool owned = false;
  };

private:
  std::vector<Node> nodes_;             // every DoF a constraint touches, the same on every rank
  std::vector<Constraint> constraints_; // the same on every rank
  std::size_t free_flyer_nodes_ = 0, max_target_nodes_ = 0;
  double reduced_mass_ = 0, gap_tolerance_ = 0, flyer_face_area_ = 0;
  MPI_Comm comm_ = MPI_COMM_SELF;
  mutable std::vector<double> buffer_, velocity_, force_, lambda_;
};

} // namespace sb::continuum
