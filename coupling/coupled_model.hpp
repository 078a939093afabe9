// The continuum-to-lattice handoff as one Model of the driver (workbench/run/model.hpp): the
// lattice (lattice/lattice_model.hpp) where the scene's [coupling] puts it, the continuum
// (continuum/explicit_solver.hpp) beyond, joined by the bridging-domain method
// (bridging_domain.hpp) across the overlap.
//
// setup():
//   1. the lattice from the tetrahedra below the overlap's far end (mesh_region.hpp: cells_below),
//      each bond's springs and each particle's mass scaled by the lattice's weight 1 - alpha(z)
//      (lattice/energy_weights.hpp);
//   2. the continuum from the hexahedra whose centre lies above the interface plane
//      (cells_above), each cell's stress, energy and mass scaled by alpha at its centre;
//   3. one time step for both, the smaller of the lattice's step in flush contact and the
//      continuum's own (both fixed for the run);
//   4. a tie per lattice particle in the overlap, to the continuum's shape functions there
//      (continuum/point_ties.hpp), and the constraint's matrix, factorised once.
// step(): the lattice kicks to v*(n+1/2); both sides' v*(n+1/2) are projected onto the ties
// (the continuum's kick was the end of its previous step); the lattice drifts and computes its
// forces; the continuum drifts, computes its forces and kicks to v*(n+3/2). Each side's contact
// and gauges are its own: the flyer is the lattice's, a gauge belongs to the side whose weight is
// the larger at its plane.
#pragma once

#include "coupling/bridging_domain.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/model.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sb::lattice {
class LatticeModel;
}
namespace sb::continuum {
class Solver;
}

namespace sb::coupling {

class CoupledModel final : public sb::Model {
public:
  CoupledModel(const Scene& scene, std::filesystem::path cache_dir, int threads,
               std::filesystem::path out_dir = {}, bool progress = false);
  ~CoupledModel() override;

  std::string name() const override { return "coupled"; }
  void setup() override;
  double setup_seconds() const override { return setup_seconds_; }
  void start(const StepOutputs& at_start) override;
  void step(const StepOutputs& at_end) override;
  double time() const override;
  double next_time() const override;
  double dt() const override;
  double stable_dt() const override;
  long steps() const override;
  std::vector<std::string> gauge_names() const override { return gauge_names_; }
  void sample(std::vector<double>& values) override;
  double max_speed() const override;
  sb::EnergyBalance energy() const override;
  void write_fields(unsigned int index) override;
  unsigned int fields_written() const override { return fields_written_; }
  std::vector<std::string> warnings() const override { return warnings_; }
  nlohmann::json summary(double loop_seconds) const override;
  double impact_force() const override; // the flyer is the lattice's
  double impact_area() const override;

  /// The ties' largest displacement mismatch |u_particle - N u_nodes| now, m: round-off, since
  /// both sides start at rest and every step's v(n+1/2) is tied.
  double tie_mismatch() const;
  std::size_t ties() const { return constraint_ ? constraint_->size() : 0; }

private:
  void build_ties();
  /// The bridging step's projection, called by the lattice between its kick and its drift.
  void project(std::vector<double>& lattice_velocity);

  const Scene scene_;
  std::filesystem::path cache_dir_, out_dir_;
  int threads_;
  bool progress_;
  OverlapWeight weight_;
  std::unique_ptr<lattice::LatticeModel> lattice_;
  std::unique_ptr<continuum::Solver> continuum_;
  std::unique_ptr<BridgingConstraint> constraint_;
  std::vector<std::size_t> tied_particles_;                 // lattice particle of each tie
  std::vector<std::array<unsigned int, 3>> tied_node_dofs_; // local x, y, z DoFs of each tied node
  mutable std::vector<double> lattice_values_, continuum_values_; // the ties' velocities
  std::size_t untied_overlap_particles_ = 0;
  std::vector<std::string> gauge_names_;
  std::vector<int> gauge_side_;        // per gauge: 0 lattice, 1 continuum
  std::vector<int> gauge_index_;       // its index in that side's gauges
  std::vector<double> side_values_[2]; // the last sample of each side's gauges
  std::vector<std::string> warnings_;
  double setup_seconds_ = 0, projection_seconds_ = 0;
  double lattice_seconds_ = 0, continuum_seconds_ = 0; // in step(), the projection in the first
  unsigned int fields_written_ = 0;
  std::vector<std::pair<double, std::vector<std::string>>> snapshots_; // coupled.pvd's parts
};

} // namespace sb::coupling
