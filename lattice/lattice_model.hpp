// The DLSM as a Model of the one driver (workbench/run/model.hpp): setup() builds the scene's
// lattice (lattice_scene.hpp), its bond groups, gauges and solver; step() is one leapfrog step of
// lattice::Solver; sample() reads the bond gauges; summary() adds the lattice's own figures
// (sizes, measured elastic constants, time step, contact, broken bonds, throughput).
#pragma once

#include "lattice/bond_gauge.hpp"
#include "lattice/lattice_scene.hpp"
#include "lattice/lattice_snapshots.hpp"
#include "lattice/lattice_solver.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/model.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

namespace sb::lattice {

/// The lattice's part of a coupled run: the mesh below z_max, and its share of the overlap's
/// energy (energy_weights.hpp), w(reference position) in [0, 1]. The particles at z >= tied_z
/// move with the continuum's interpolated field (the coupling's ties), which leaves them no
/// non-affine relaxation: the bonds between two of them get the affine calibration (the relaxed
/// alpha's 1 / kappa_M, or the matched alpha's two spring factors, taken back), or the tied
/// lattice is stiffer than the material by 1 / kappa_M (9 % for marble).
struct LatticeRegion {
  double z_max = 0;
  double tied_z = 0;
  std::function<double(const Vec3&)> weight;
};

class LatticeModel final : public sb::Model {
public:
  /// `progress`: print the lattice's sizes and time step when set up (stderr).
  LatticeModel(const Scene& scene, std::filesystem::path cache_dir, int threads,
               std::filesystem::path out_dir = {}, bool progress = false,
               std::optional<LatticeRegion> region = std::nullopt);

  std::string name() const override { return "lattice"; }
  void setup() override;
  double setup_seconds() const override { return setup_seconds_; }
  void start(const StepOutputs& at_start) override;
  void step(const StepOutputs& at_end) override;
  double time() const override { return solver_->time(); }
  double next_time() const override { return solver_->time() + solver_->dt(); }
  double dt() const override { return solver_->dt(); }
  double stable_dt() const override { return solver_->bound().dt_critical; }
  long steps() const override { return solver_->steps(); }
  std::vector<std::string> gauge_names() const override { return gauges_->names(); }
  void sample(std::vector<double>& values) override;
  double max_speed() const override { return max_speed_; }
  sb::EnergyBalance energy() const override;
  void write_fields(unsigned int index) override;
  unsigned int fields_written() const override;
  std::vector<std::string> warnings() const override { return warnings_; }
  nlohmann::json summary(double loop_seconds) const override;
  double impact_force() const override;
  double impact_area() const override { return impact_area_; }

  /// What `check` shows: the summary's setup part with the time step, the step estimate and the
  /// step once in contact.
  nlohmann::json description() const;
  const Solver& solver() const { return *solver_; }
  Solver& solver() { return *solver_; } // a coupled run's hook and time step

private:
  const Scene scene_; // a copy: the model may outlive the caller's scene
  std::filesystem::path cache_dir_, out_dir_;
  int threads_;
  bool progress_;
  std::optional<LatticeRegion> region_;
  nlohmann::json setup_json_; // describe_model(): sizes, bodies, porosity, gauges
  std::vector<double> initial_velocity_;
  double gauge_slab_ = 0;
  std::optional<BondGauges> gauges_;
  std::unique_ptr<Solver> solver_;
  std::optional<SnapshotWriter> snapshots_;
  std::vector<std::string> warnings_;
  double setup_seconds_ = 0, max_speed_ = 0;
  int flyer_component_ = -1; // the flyer's bonded component (-1: no flyer contact)
  double impact_area_ = 0;   // m^2, the flyer's boundary faces facing +z
};

} // namespace sb::lattice
