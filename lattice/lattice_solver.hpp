// The DLSM time loop: explicit central difference (leapfrog, velocities at half steps) over a
// built lattice, its bond groups (one law each), roller constraints and flyer/specimen contact.
//
// One step:  v_{n+1/2} = v_{n-1/2} + dt a_n  (mass-proportional damping c: the implicit-in-v
//            form [(1 - c dt/2) v + dt a] / (1 + c dt/2)),  u_{n+1} = u_n + dt v_{n+1/2},
//            then the forces at u_{n+1}: local strains -> bond groups, one pass per bond (the
//            law, f_n, f_s, added to both particles and H; bonded_forces.hpp) (-> conservative
//            multi-body shear) -> contact -> rollers;
//            with bond dashpots (lattice.bond_viscosity) f_n += c (v_j - v_i) . n on v_{n+1/2}
//            (compression only on a broken bond); with every law linear, no shear springs and
//            no dashpots, one fused pass without laws or per-bond results (per-bond forces
//            then computed only when the gauges ask); and when
//            besides there is one thread and no contact, rollers or damping, the whole step runs
//            in a LinearSpringNetwork (its own layout; u, v, f copied back when asked for).
// The time step is safety x the Gershgorin bound (stable_time_step.hpp; with dashpots the damped
// one), or with TimeStepMode::measured safety x 2 / the Lanczos omega_max with the contact's rows
// (lattice_frequency.hpp), printed at start and lowered (never raised) when contact candidates
// stiffen a row.
// No allocation happens inside step().
#pragma once

#include "lattice/bond_gauge.hpp"
#include "lattice/bond_group.hpp"
#include "lattice/bonded_forces.hpp"
#include "lattice/force_gather.hpp"
#include "lattice/lattice.hpp"
#include "lattice/linear_spring_network.hpp"
#include "lattice/rollers.hpp"
#include "lattice/stable_time_step.hpp"
#include "lattice/surface_contact.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace sb::lattice {

struct SolverSettings {
  ShearForm shear_form = ShearForm::conservative;
  double dt_safety = 0.5;
  TimeStepMode time_step = TimeStepMode::bound; // omega_max: Gershgorin bound or measured
  double damping = 0.0;                         // 1/s, mass proportional
  double bond_viscosity = 0.0;           // damping ratio of the bond dashpots (bond_group.hpp)
  double contact_stiffness_factor = 2.0; // penalty = factor x K_p (surface_contact.hpp)
  bool contact = true;
  int threads = 1;
  double velocity_limit = 0.0; // m/s; |v| above it (or non-finite) is an instability
  /// false keeps the general step even where the single-pass LinearSpringNetwork would do (a
  /// coupled run's velocity hook needs the kick and the drift apart).
  bool single_pass_network = true;
};

/// Energies at the current step, J. `kinetic` uses the leapfrog form 1/2 m v_{n-1/2}.v_{n+1/2},
/// which a linear conservative system keeps exactly (the plain 1/2 m v_n^2 + W oscillates by
/// O((omega dt)^2)).
struct EnergyBalance {
  double kinetic = 0;
  double spring = 0;     // recoverable energy of the bonds (normal + shear)
  double contact = 0;    // penalty energy of active flyer/specimen contacts
  double dissipated = 0; // by the bond laws (breakage, damage, plasticity)
  double damping = 0;    // numerical: mass-proportional damping and the bond dashpots
  double total() const { return kinetic + spring + contact + dissipated + damping; }
};

class Solver {
public:
  Solver(Lattice lattice, std::vector<std::unique_ptr<BondGroup>> groups, RollerConstraints rollers,
         const SolverSettings& settings);

  /// Sets the initial velocity field (3 per particle; rollers are applied) and computes the
  /// forces at t = 0. Call once before step().
  void start(const std::vector<double>& velocity);
  /// One central-difference step. Throws RunError on instability (checked every
  /// check_interval steps and whenever `check` is set).
  void step(bool check = false);

  /// Called in every step between the kick and the drift with v_{n+1/2} (3 per particle), which
  /// it may change (the coupling's projection onto its ties, coupling/bridging_domain.hpp);
  /// rollers are applied again after it. Throws std::logic_error on a single-pass network
  /// (SolverSettings::single_pass_network).
  using VelocityHook = std::function<void(std::vector<double>& velocity)>;
  void set_velocity_hook(VelocityHook hook);
  /// dt = min(dt, `dt`) (call before start()): a coupled run's two sides step together.
  void limit_time_step(double dt);

  double time() const { return time_; }
  long steps() const { return step_; }
  double dt() const { return dt_; }
  double dt_initial() const { return dt_initial_; }
  /// The bound dt() is safety x the critical step of (with lattice.time_step = "measured" the
  /// measured omega plus the contact's rows; else the Gershgorin rows, contact included).
  const TimeStepBound& bound() const { return bound_; }
  /// The Gershgorin bound of the bonded springs alone in the "bound" mode; empty (omega_max 0)
  /// in the "measured" mode, which does not compute the rows.
  const TimeStepBound& gershgorin_bound() const { return gershgorin_; }
  /// The measured bonded omega_max, rad/s (lattice_frequency.hpp); 0 in the "bound" mode.
  double measured_omega() const { return omega_measured_; }
  /// The step once every surface particle is in contact (SurfaceContact::flush_bound), never
  /// above dt(); dt() itself is lowered to what the active candidates need as they come.
  double dt_in_flush_contact() const;
  double first_contact_time() const { return first_contact_; } // < 0 before any contact
  std::size_t active_contacts() const { return active_contacts_; }

  const Lattice& lattice() const { return lattice_; }
  const std::vector<std::unique_ptr<BondGroup>>& groups() const { return groups_; }
  /// f_n, f_s of every bond at the current step (computed here on demand when the fused
  /// linear-spring pass skipped the per-bond sweep), or of the bonds record_bond_forces named.
  const BondForces& bond_forces() const;
  /// H of the last force evaluation (6 per particle), null without the conservative shear.
  const double* hstress() const { return work_.hstress.empty() ? nullptr : work_.hstress.data(); }
  /// From now on the sweeps store the per-bond forces of `bonds` only (a run's gauge bonds;
  /// bond_forces() then throws std::logic_error for any other bond). Call before start() so the
  /// every-bond rows are never allocated (after start() it throws std::logic_error).
  void record_bond_forces(const std::vector<int>& bonds);
  /// True when every law is linear, the shear form is none and there are no dashpots: one fused
  /// force pass per step.
  bool fused_linear_springs() const { return fused_; }
  /// True when the step runs in a LinearSpringNetwork (see above).
  bool spring_network() const { return network_ != nullptr; }
  const std::vector<double>& displacement() const { return sync(), u_; }
  const std::vector<double>& velocity() const { return sync(), v_; } // v_{n-1/2}
  const std::vector<double>& force() const { return sync(), f_; }
  const SurfaceContact& contact() const { return contact_; }
  const RollerConstraints& rollers() const { return rollers_; }
  const SolverSettings& settings() const { return settings_; }

  EnergyBalance energy() const;
  /// Memory of the integrator state this solver allocated (vectors' capacity), bytes; the
  /// lattice's own arrays are lattice()'s (law history and contact not counted).
  std::size_t state_bytes() const;
  /// Throws RunError if any velocity or force is non-finite or |v| > velocity_limit; returns the
  /// largest particle speed |v(n-1/2)|, m/s.
  double check_stability() const;

  static constexpr long check_interval = 50;

private:
  void compute_forces();
  /// v += kick a (with the damping), u += dt v, rollers' constrained components taken back.
  void kick_drift(double kick, double dt);
  void drift(double dt); // u += dt v, the rollers as above
  BondSweepInput sweep_input() const;
  void update_time_step();
  /// safety x the critical step of bound b, shortened for the dashpots (stable_time_step.hpp).
  double stable_step(const TimeStepBound& b) const;
  /// The mode's bound with the contact rows `extra` (indexed as SurfaceContact's; empty: none).
  TimeStepBound step_bound(const std::vector<double>& extra, const std::vector<int>& index) const;
  /// Copies u, v, f back from the spring network when it holds a newer state.
  void sync() const;

  Lattice lattice_;
  std::vector<std::unique_ptr<BondGroup>> groups_;
  RollerConstraints rollers_;
  SolverSettings settings_;
  SurfaceContact contact_;
  std::vector<double> inv_mass_;
  std::vector<double> dashpot_; // c per bond, N s/m (lattice.bond_viscosity; empty without)
  mutable std::vector<double> dashpot_rate_; // w of each bond's last update (BondSweepInput)
  std::vector<BondGroup*> group_ptrs_;       // groups_, for the pipeline
  mutable std::vector<double> u_, v_, f_;    // (mutable: sync())
  std::unique_ptr<LinearSpringNetwork> network_;
  mutable long synced_step_ = 0;       // step u_, v_, f_ belong to (with a network)
  mutable BondedWork work_;            // strains, H, per-bond forces (mutable: bond_forces())
  mutable long bond_forces_step_ = -1; // step work_.forces belongs to (fused pass only)
  bool fused_ = false;
  bool started_ = false;              // start() was called
  std::vector<double> thread_forces_; // the fused pass's partial forces of threads 1..
  std::vector<double> bonded_bound_;
  TimeStepBound bound_, gershgorin_;
  double omega_measured_ = 0; // rad/s, bonded springs (lattice.time_step = "measured")
  VelocityHook velocity_hook_;
  double dt_ = 0, dt_prev_ = 0, dt_initial_ = 0, time_ = 0;
  long step_ = 0;
  double first_contact_ = -1;
  std::size_t active_contacts_ = 0;
  double damping_loss_ = 0;
  double damping_rate_ = 0; // gamma_max of the bond dashpots, 1/s (0 without)
};

} // namespace sb::lattice
