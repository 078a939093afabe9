#include "lattice/lattice_solver.hpp"

#include "lattice/lattice_frequency.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace sb::lattice {

Solver::Solver(Lattice lattice, std::vector<std::unique_ptr<BondGroup>> groups,
               RollerConstraints rollers, const SolverSettings& settings)
    : lattice_(std::move(lattice)), groups_(std::move(groups)), rollers_(std::move(rollers)),
      settings_(settings), contact_(lattice_, settings.contact_stiffness_factor) {
  const std::size_t n = lattice_.particle_count();
  inv_mass_.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    inv_mass_[p] = 1.0 / lattice_.particles.mass[p];
  u_.assign(3 * n, 0.0);
  v_.assign(3 * n, 0.0);
  f_.assign(3 * n, 0.0);
  for (const auto& g : groups_)
    group_ptrs_.push_back(g.get());
  fused_ = settings_.shear_form == ShearForm::none && settings_.bond_viscosity == 0 &&
           std::all_of(groups_.begin(), groups_.end(), [](const auto& g) { return g->linear(); });
  if (!(settings_.bond_viscosity >= 0 && settings_.bond_viscosity <= 1))
    throw InputError(fmt::format("lattice: bond_viscosity = {} is not a damping ratio in [0, 1]",
                                 settings_.bond_viscosity));
  if (settings_.bond_viscosity > 0) {
    // Each bond's dashpot at the damping ratio zeta of its two-particle mode: c = 2 zeta
    // sqrt(k_n mu), mu the reduced mass.
    const Bonds& B = lattice_.bonds;
    const auto& m = lattice_.particles.mass;
    dashpot_.resize(lattice_.bond_count());
    dashpot_rate_.assign(lattice_.bond_count(), 0.0);
    for (std::size_t b = 0; b < dashpot_.size(); ++b) {
      const double mi = m[B.i[b]], mj = m[B.j[b]];
      dashpot_[b] = 2.0 * settings_.bond_viscosity * std::sqrt(B.kn[b] * mi * mj / (mi + mj));
    }
    damping_rate_ = damping_rate_bound(lattice_, dashpot_);
  }
  // Largest tangent stiffness of each body's normal springs relative to k_n.
  std::vector<double> tangent(lattice_.body_names.size(), 1.0);
  for (const auto& g : groups_) {
    const double t = g->tangent_ratio();
    for (std::size_t b = g->begin(); b < g->end(); ++b)
      tangent[lattice_.bonds.body[b]] = std::max(tangent[lattice_.bonds.body[b]], t);
  }
  // Each mode computes what its step needs: the Gershgorin rows, or the measured omega (a
  // measured run pays nothing for rows it would not use; bench/lattice_time_step sets the two
  // side by side). Both before the CSR rows may be dropped.
  if (settings_.time_step == TimeStepMode::measured)
    omega_measured_ =
        measured_omega_max(lattice_, settings_.shear_form, tangent, settings_.threads);
  else
    bonded_bound_ =
        bonded_stiffness_bound(lattice_, settings_.shear_form, tangent, settings_.threads);
  // What the configuration does not use is not kept: without shear springs no strains and no
  // strain stencil; with the fused pass the per-bond forces only when the gauges ask.
  if (settings_.shear_form == ShearForm::none) lattice_.stencil = StrainStencil{};
  if (!fused_) work_ = BondedWork(lattice_, settings_.shear_form);
  if (fused_ && settings_.single_pass_network && settings_.threads == 1 &&
      !(settings_.contact && contact_.enabled()) && rollers_.size() == 0 &&
      settings_.damping == 0) {
    network_ = std::make_unique<LinearSpringNetwork>(lattice_);
    lattice_.adjacency = Adjacency{}; // nothing after this point walks the CSR rows
  }
  if (settings_.time_step == TimeStepMode::bound)
    gershgorin_ = time_step_bound(bonded_bound_, lattice_.particles.mass);
  bound_ = step_bound({}, {});
  dt_ = dt_prev_ = dt_initial_ = stable_step(bound_);
  if (!(dt_ > 0))
    throw InputError(fmt::format("lattice: no positive time step (dt_safety = {}, bound {} s)",
                                 settings_.dt_safety, bound_.dt_critical));
}

double Solver::dt_in_flush_contact() const {
  if (!(settings_.contact && contact_.enabled())) return dt_;
  return std::min(dt_, stable_step(step_bound(contact_.flush_bound(), contact_.surface_row())));
}

TimeStepBound Solver::step_bound(const std::vector<double>& extra,
                                 const std::vector<int>& index) const {
  if (settings_.time_step == TimeStepMode::measured)
    return measured_time_step_bound(omega_measured_, extra, index, lattice_.particles.mass);
  if (extra.empty()) return gershgorin_;
  return time_step_bound(bonded_bound_, extra, index, lattice_.particles.mass);
}

double Solver::stable_step(const TimeStepBound& b) const {
  return settings_.dt_safety * damped_time_step(b, damping_rate_);
}

void Solver::update_time_step() {
  bound_ = step_bound(contact_.stiffness_bound(), contact_.surface_row());
  dt_ = std::min(dt_, stable_step(bound_));
}

void Solver::set_velocity_hook(VelocityHook hook) {
  if (network_)
    throw std::logic_error("lattice: a velocity hook needs SolverSettings::single_pass_network "
                           "= false");
  velocity_hook_ = std::move(hook);
}

void Solver::limit_time_step(double dt) {
  if (!(dt > 0))
    throw InputError(fmt::format("lattice: time step limit {:.4g} ns is not positive", dt * 1e9));
  dt_ = dt_prev_ = dt_initial_ = std::min(dt_, dt);
}

BondSweepInput Solver::sweep_input() const {
  sync();
  BondSweepInput in;
  in.bonds = &lattice_.bonds;
  in.u = u_.data();
  in.strain = settings_.shear_form != ShearForm::none ? work_.strain.data() : nullptr;
  in.time = time_;
  in.dt = dt_prev_;
  in.threads = settings_.threads;
  if (!dashpot_.empty()) {
    in.dashpot = dashpot_.data();
    in.v = v_.data();
    in.dashpot_rate = dashpot_rate_.data();
  }
  return in;
}

void Solver::record_bond_forces(const std::vector<int>& bonds) {
  if (started_)
    throw std::logic_error("Solver::record_bond_forces after start(): the rows would be empty");
  work_.forces.record(lattice_.bond_count(), bonds);
  bond_forces_step_ = -1;
}

const BondForces& Solver::bond_forces() const {
  if (fused_ && bond_forces_step_ != step_) {
    // Linear, stateless laws: a sweep changes nothing but the forces.
    sweep_bonds(lattice_, settings_.shear_form, group_ptrs_, sweep_input(), work_);
    bond_forces_step_ = step_;
  }
  return work_.forces;
}

void Solver::compute_forces() {
  const int nt = settings_.threads;
  if (fused_) {
    linear_normal_spring_forces(lattice_, u_.data(), f_.data(), thread_forces_, nt);
  } else {
    bonded_forces(lattice_, settings_.shear_form, group_ptrs_, sweep_input(), work_, f_.data());
  }
  if (settings_.contact && contact_.enabled()) {
    if (contact_.update(u_.data(), false, nt)) update_time_step();
    active_contacts_ = contact_.add_forces(u_.data(), f_.data(), nt);
    if (active_contacts_ > 0 && first_contact_ < 0) first_contact_ = time_;
  }
  rollers_.project(f_.data());
}

void Solver::start(const std::vector<double>& velocity) {
  started_ = true;
  if (velocity.size() != v_.size())
    throw InputError(fmt::format("lattice: initial velocity has {} values for {} particles",
                                 velocity.size(), lattice_.particle_count()));
  std::fill(u_.begin(), u_.end(), 0.0);
  std::fill(v_.begin(), v_.end(), 0.0); // (the dashpots of the first forces see the rest state)
  std::fill(dashpot_rate_.begin(), dashpot_rate_.end(), 0.0);
  time_ = 0;
  step_ = 0;
  synced_step_ = 0;       // u_, v_, f_ are the current state from here on
  bond_forces_step_ = -1; // per-bond forces of an earlier start are stale
  if (settings_.contact && contact_.enabled()) {
    contact_.update(u_.data(), true, settings_.threads);
    update_time_step();
  }
  compute_forces();
  // v_{-1/2} = v_0 - dt/2 a_0, so that the first kick gives v_{1/2} = v_0 + dt/2 a_0.
  v_ = velocity;
  rollers_.project(v_.data());
  const std::size_t n = lattice_.particle_count();
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a)
      v_[3 * p + a] -= 0.5 * dt_ * f_[3 * p + a] * inv_mass_[p];
  dt_prev_ = dt_;
  if (network_) network_->load(u_.data(), v_.data(), f_.data());
  check_stability();
}

void Solver::sync() const {
  if (network_ && synced_step_ != step_) {
    network_->store(u_.data(), v_.data(), f_.data());
    synced_step_ = step_;
  }
}

void Solver::step(bool check) {
  const double dt = dt_, kick = 0.5 * (dt_prev_ + dt_);
  if (network_) {
    network_->step(kick, dt); // kick, drift and the new forces in one pass
  } else if (velocity_hook_) {
    kick_drift(kick, 0.0);
    velocity_hook_(v_);
    drift(dt);
  } else {
    kick_drift(kick, dt);
  }
  dt_prev_ = dt;
  time_ += dt;
  ++step_;
  if (!network_) compute_forces();
  if (check || step_ % check_interval == 0) check_stability();
}

void Solver::kick_drift(double kick, double dt) {
  const long n = static_cast<long>(lattice_.particle_count());
  const double c = settings_.damping;
  double* v = v_.data();
  double* u = u_.data();
  const double* f = f_.data();
  const double* im = inv_mass_.data();
  const double* m = lattice_.particles.mass.data();
  // Kick and drift in one pass; roller particles are corrected afterwards (their constrained
  // velocity components removed, and the drift those components made taken back).
  if (c > 0) {
    const double lo = 1.0 - 0.5 * c * kick, hi = 1.0 / (1.0 + 0.5 * c * kick);
    double loss = 0;
#pragma omp parallel for num_threads(settings_.threads) schedule(static) reduction(+ : loss)
    for (long p = 0; p < n; ++p)
      for (int a = 0; a < 3; ++a) {
        const double v_old = v[3 * p + a];
        const double v_new = (lo * v_old + kick * f[3 * p + a] * im[p]) * hi;
        const double v_mid = 0.5 * (v_old + v_new);
        loss += c * m[p] * v_mid * v_mid * kick;
        v[3 * p + a] = v_new;
        u[3 * p + a] += dt * v_new;
      }
    damping_loss_ += loss;
  } else {
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
    for (long p = 0; p < n; ++p)
      for (int a = 0; a < 3; ++a) {
        v[3 * p + a] += kick * f[3 * p + a] * im[p];
        u[3 * p + a] += dt * v[3 * p + a];
      }
  }
  rollers_.project_drift(v, u, dt);
}

void Solver::drift(double dt) {
  const long n = static_cast<long>(3 * lattice_.particle_count());
  double* u = u_.data();
  const double* v = v_.data();
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (long k = 0; k < n; ++k)
    u[k] += dt * v[k];
  rollers_.project_drift(v_.data(), u, dt);
}

std::size_t Solver::state_bytes() const {
  std::size_t b = 0;
  const std::array<const std::vector<double>*, 12> all{&dashpot_,
                                                       &dashpot_rate_,
                                                       &inv_mass_,
                                                       &u_,
                                                       &v_,
                                                       &f_,
                                                       &work_.strain,
                                                       &work_.hstress,
                                                       &bonded_bound_,
                                                       &thread_forces_,
                                                       &work_.forces.packed,
                                                       &work_.force};
  for (const auto* v : all)
    b += v->capacity() * sizeof(double);
  b += work_.forces.recorded.capacity() * sizeof(std::uint64_t) +
       work_.forces.rows_before.capacity() * sizeof(int);
  return b + (network_ ? network_->bytes() : 0);
}

EnergyBalance Solver::energy() const {
  sync();
  EnergyBalance e;
  const std::size_t n = lattice_.particle_count();
  const double c = settings_.damping, dt = dt_;
  for (std::size_t p = 0; p < n; ++p) {
    const double m = lattice_.particles.mass[p];
    for (int a = 0; a < 3; ++a) {
      const double vm = v_[3 * p + a];
      double vp = vm + dt * f_[3 * p + a] * inv_mass_[p];
      if (c > 0)
        vp = ((1.0 - 0.5 * c * dt) * vm + dt * f_[3 * p + a] * inv_mass_[p]) / (1.0 + 0.5 * c * dt);
      e.kinetic += 0.5 * m * vm * vp;
    }
  }
  // Rollers zero the constrained components of v_{n+1/2}; so does the step, so the product above
  // is only exact when f is projected too (it is, in compute_forces).
  const BondSweepInput in = sweep_input();
  for (const auto& g : groups_) {
    e.spring += g->stored_energy(in);
    e.dissipated += g->dissipated();
    e.damping += g->dashpot_dissipated();
  }
  if (settings_.contact) e.contact = contact_.energy(u_.data());
  e.damping += damping_loss_;
  return e;
}

double Solver::check_stability() const {
  sync();
  const std::size_t n = lattice_.particle_count();
  const double limit = settings_.velocity_limit;
  int worst = -1;
  double worst_v = 0;
  bool finite = true;
  for (std::size_t p = 0; p < n && finite; ++p) {
    double v2 = 0;
    for (int a = 0; a < 3; ++a) {
      v2 += v_[3 * p + a] * v_[3 * p + a];
      if (!std::isfinite(f_[3 * p + a]) || !std::isfinite(v_[3 * p + a])) finite = false;
    }
    if (!finite || v2 > worst_v) {
      worst_v = v2;
      worst = static_cast<int>(p);
    }
  }
  worst_v = std::sqrt(worst_v);
  if (finite && (limit <= 0 || worst_v <= limit)) return worst_v;
  double x[3];
  for (int a = 0; a < 3; ++a)
    x[a] = lattice_.particles.position[3 * worst + a] + u_[3 * worst + a];
  const std::string what =
      finite ? fmt::format("|v| = {:.4g} m/s exceeds the limit {:.4g} m/s", worst_v, limit)
             : std::string("has a non-finite velocity or force");
  const int bonds = lattice_.adjacency.row.empty()
                        ? -1
                        : lattice_.adjacency.row[worst + 1] - lattice_.adjacency.row[worst];
  // The advice follows what was measured: a time step too large grows the fastest mode of every
  // particle at once from round-off (non-finite soon after); a particle that runs away alone
  // while its neighbours stay bounded is a mechanism or a law, and a smaller step only delays it.
  const std::string advice =
      !finite ? fmt::format("if lowering lattice.dt_safety (now {}) does not move the failure, the "
                            "cause is the model, not the step",
                            settings_.dt_safety)
              : fmt::format("a particle running away alone is not a time-step instability "
                            "(lowering lattice.dt_safety, now {}, only delays it): its local "
                            "stiffness is indefinite. Measured causes: a body with nu > 0.25 has "
                            "negative shear springs (k_s / k_n = (1 - 4 nu) / (1 + nu)), which a "
                            "particle with bonds thinned by porosity or a free rim cannot hold "
                            "(the shear form is '{}'; above nu = 0.36 even the full lattice is "
                            "indefinite)",
                            settings_.dt_safety, shear_form_name(settings_.shear_form));
  throw RunError(fmt::format(
      "lattice: unstable at step {} (t = {:.6g} us): particle {} (mesh node {}, {} bonds), now at "
      "({:.4g}, {:.4g}, {:.4g}) mm, in body '{}' {}; {}",
      step_, time_ * 1e6, worst, lattice_.particles.mesh_node[worst], bonds, x[0] * 1e3, x[1] * 1e3,
      x[2] * 1e3, lattice_.body_names[lattice_.particles.body[worst]], what, advice));
}

} // namespace sb::lattice
