// What a method implements so that the one time-loop driver (driver.hpp) can run it: the
// interface both the lattice (lattice/lattice_model.hpp) and the continuum
// (continuum/explicit_solver.hpp) implement, after the operator / driver split of deal.II step-48
// and Laghos (the operator owns its state and its time-step estimate; the loop lives elsewhere).
//
// The driver calls setup() (or receives a model already set up), start(), then step() until the
// end time, reading gauges, fields and the energy balance at the times it chooses. It owns the
// output cadence, gauges.csv, the progress line, the energy history and the summary's common
// keys; the model reports its own figures through summary().
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb {

/// The energy balance of one moment of a run, J, in the same terms for every method.
struct EnergyBalance {
  double kinetic = 0;    // the leapfrog's conserved form 1/2 v(n-1/2) . M v(n+1/2)
  double stored = 0;     // recoverable: springs (lattice), strain and EOS energy (continuum)
  double dissipated = 0; // by the laws: breakage, damage, plasticity
  double numerical = 0;  // by the scheme's own damping (lattice) or artificial viscosity
  double contact = 0;    // held by the penalty contact (lattice) or lost by the kinematic one
  double total() const { return kinetic + stored + dissipated + numerical + contact; }
};

nlohmann::json to_json(const EnergyBalance& e);

/// What the driver will read at the end of a step. A model may prepare it during the step (the
/// continuum records the quadrature stresses during its force pass only when gauges or fields
/// are due, and keeps v(n-1/2) only when the energy or the gauges need it).
struct StepOutputs {
  bool gauges = false;
  bool fields = false;
  bool energy = false;
};

class Model {
public:
  virtual ~Model() = default;

  virtual std::string name() const = 0; // "lattice", "continuum"
  /// Builds everything the run needs (mesh or lattice, operators, contact, gauges, time step).
  virtual void setup() = 0;
  virtual double setup_seconds() const = 0;

  /// Initial conditions and the forces at t = 0; `at_start` as for step().
  virtual void start(const StepOutputs& at_start) = 0;
  /// One explicit step, to next_time(). Throws RunError when the state goes unstable.
  virtual void step(const StepOutputs& at_end) = 0;
  virtual double time() const = 0;
  virtual double next_time() const = 0; // the time the next step() reaches
  virtual double dt() const = 0;        // the step the next step() takes, s
  virtual double stable_dt() const = 0; // the model's own estimate of the critical step, s
  virtual long steps() const = 0;

  virtual std::vector<std::string> gauge_names() const = 0;
  /// The gauges' values at time() (stress, Pa, compression positive); checks the state's
  /// stability first (throws RunError naming where it failed).
  virtual void sample(std::vector<double>& values) = 0;
  /// Largest speed seen at the samples, m/s (over every rank).
  virtual double max_speed() const = 0;
  virtual EnergyBalance energy() const = 0;
  /// Writes the fields at time() as snapshot number `index` (VTU) and updates the PVD list.
  virtual void write_fields(unsigned int index) = 0;
  virtual unsigned int fields_written() const = 0;

  /// The flyer's impact face, an interface gauge that needs no cut bonds or quadrature points:
  /// the contact force the specimen exerts on the flyer (N, compressive positive, against the
  /// impact direction +z) at time(), and the area of the face (m^2, the flyer's boundary facing
  /// +z). Their ratio is the mean normal stress over the face. An area of 0 means the model has
  /// no flyer contact (no impact_face.csv).
  virtual double impact_force() const { return 0; }
  virtual double impact_area() const { return 0; }

  /// True when the run should end after the current step (SIGINT / SIGTERM); collective where
  /// the model runs on several ranks.
  virtual bool stop_requested();
  /// This process writes the run's files (rank 0 of an MPI run).
  virtual bool writes_files() const { return true; }
  /// Warnings the model found at setup (run length, resolution), also printed by the driver.
  virtual std::vector<std::string> warnings() const { return {}; }
  /// The model's own figures for summary.json (sizes, time-step details, contact, laws...);
  /// `loop_seconds` is the wall time of the time loop, for throughput figures.
  virtual nlohmann::json summary(double loop_seconds) const = 0;
};

} // namespace sb
