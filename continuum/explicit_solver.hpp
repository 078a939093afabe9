// The explicit elastodynamics solver (after deal.II step-48 / step-8): setup() builds the mesh,
// DoFs, matrix-free operator, lumped mass, rollers, contact and gauges and picks dt; apply()
// evaluates the force; start() / step() advance it under the one driver (workbench/run/driver.hpp,
// the solver is a sb::Model); write_fields() writes VTU fields.
//
// Central difference (leapfrog) with the diagonal Gauss-Lobatto mass M:
//   r_n = f_contact(u_n) - f_int(u_n, v_{n-1/2}),  a_n = M^-1 r_n (rollers projected out),
//   v_{n+1/2} = v_{n-1/2} + dt a_n   (dt/2 on the first step),   u_{n+1} = u_n + dt v_{n+1/2}.
// dt = cfl * min(min_cells(h / c), 2 / omega_max): h = V_cell / A_max_face / degree (the cell's
// thickness across its largest face, per node spacing), c the law's elastic wave speed, omega_max
// the highest frequency of M^-1 K (K: the elastic operator, by Lanczos through the force routine
// itself, omega_max.hpp; the kinematic contact adds no stiffness). On degree-1 meshes h/c is the
// smaller (the default cfl 0.9, LS-DYNA's TSSFAC with the same h, gives 0.77 x the stable limit on
// the headline mesh); for degree 2, and a single free cell, 2/omega_max is. A cfl that puts dt
// above 0.95 x 2/omega_max is refused at setup, with the largest one that is accepted.
#pragma once

#include "continuum/contact.hpp"
#include "continuum/dof_nodes.hpp"
#include "continuum/gauges.hpp"
#include "continuum/material_model.hpp"
#include "continuum/rollers.hpp"
#include "workbench/geometry/mesh.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/model.hpp"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

namespace sb::continuum {

struct SolverOptions {
  std::filesystem::path out_dir; // gauges.csv, fields/ (empty: write nothing)
  int threads = 1;
  bool progress = false; // dt line on stderr at setup (rank 0)
  MPI_Comm comm = MPI_COMM_WORLD;
  std::filesystem::path cache_dir; // the mesh cache (also keeps the ordered hex cells); empty: none
};

/// Degree-independent face of the solver, so callers need not be templates. Its energy()
/// (all ranks summed): kinetic 1/2 v(n-1/2) . M v(n+1/2); stored: the laws' elastic and EOS
/// energy; dissipated: plastic work and damage; numerical: the artificial viscosity's work;
/// contact: lost by the kinematic contact (node pairs closing). All cumulative.
class Solver : public sb::Model {
public:
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;
  /// Meshes the scene's geometry (hexahedra at continuum.mesh_size, the mesh cache) and sets up.
  void setup() override = 0;
  /// The same on a mesh the caller has (tests, benchmarks, hand-made meshes).
  virtual void setup(const sb::Mesh& mesh) = 0;
  /// Internal force only (matrix-free), f = f_int(u, v).
  virtual void internal_force(const Vector& u, const Vector& v, Vector& f,
                              const ForceOptions& opt) = 0;

  virtual const dealii::DoFHandler<3>& dof_handler() const = 0;
  virtual const dealii::Mapping<3>& mapping() const = 0;
  virtual MaterialModel& model() = 0;
  virtual void initialize_vector(Vector& v) const = 0;
  /// Contact pairs carrying force at the last step.
  virtual unsigned int closed_pairs() const = 0;

  // The continuum's side of a coupled run (coupling/coupled_model.hpp).
  /// Before setup: each cell's share of the energy, w(cell centre) in (0, 1]
  /// (MaterialModel::set_cell_weights); setup throws RunError for a weight outside it.
  virtual void set_energy_weight(std::function<double(const dealii::Point<3>&)> weight) = 0;
  /// After setup, before start: dt = min(dt, `dt`).
  virtual void limit_time_step(double dt) = 0;
  /// The step after the next one (the next step's kick spans half of each), at most dt(): the
  /// continuum follows the lattice's step, which contact can lower.
  virtual void set_following_time_step(double dt) = 0;
  /// Lets `change` alter v_{n+1/2} (the kick of the last step done), then applies the rollers.
  virtual void change_velocity(const std::function<void(Vector& velocity)>& change) = 0;
  virtual const Vector& lumped_mass() const = 0;  // weighted, per DoF
  virtual const Vector& displacement() const = 0; // u_n
  virtual const NodeTable& node_table() const = 0;
  virtual std::size_t memory_bytes() const = 0; // matrix-free operator data + law states
};

/// A solver of the scene's degree (scene.continuum.degree: 1 or 2).
std::unique_ptr<Solver> make_solver(const sb::Scene& scene, const SolverOptions& options);

} // namespace sb::continuum
