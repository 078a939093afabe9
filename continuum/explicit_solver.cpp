#include "continuum/explicit_solver.hpp"

#include "continuum/internal_force.hpp"
#include "continuum/mesh_import.hpp"
#include "continuum/omega_max.hpp"
#include "workbench/base/error.hpp"
#include "workbench/base/lanczos.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/run/interrupt.hpp"
#include "workbench/run/progress.hpp"

#include <stdexcept>

#include <deal.II/base/mpi.templates.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/numerics/data_out.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>

namespace sb::continuum {

namespace {

constexpr unsigned long kInterruptCheckInterval = 20; // steps between looks at SIGINT / SIGTERM

template <int degree> class ExplicitSolver final : public Solver {
public:
  ExplicitSolver(const sb::Scene& scene, const SolverOptions& options)
      : scene_(scene), opt_(options), comm_(options.comm),
        rank_(dealii::Utilities::MPI::this_mpi_process(options.comm)),
        fe_(dealii::FE_Q<3>(dealii::QGaussLobatto<1>(degree + 1)), 3) {}

  std::string name() const override { return "continuum"; }
  void setup() override;
  void setup(const sb::Mesh& mesh) override;
  double setup_seconds() const override { return setup_seconds_; }
  /// r = f_contact - f_int(u, v) (contact from u, v, opt.dt, opt.velocity_step); returns the
  /// work of the contact forces over the step.
  SurfaceContact::Work apply(const Vector& u, const Vector& v, Vector& r, const ForceOptions& opt);
  void internal_force(const Vector& u, const Vector& v, Vector& f,
                      const ForceOptions& opt) override {
    op_.apply(u, v, f, opt);
  }
  void start(const StepOutputs& at_start) override;
  void step(const StepOutputs& at_end) override;
  double time() const override {
    return time_at_change_ + static_cast<double>(n_ - step_at_change_) * dt_;
  }
  double next_time() const override {
    return time_at_change_ + static_cast<double>(n_ + 1 - step_at_change_) * dt_;
  }
  double dt() const override { return dt_; }
  double stable_dt() const override { return stable_dt_; }
  long steps() const override { return static_cast<long>(n_); }
  std::vector<std::string> gauge_names() const override;
  void sample(std::vector<double>& values) override;
  double max_speed() const override { return dealii::Utilities::MPI::max(max_speed_, comm_); }
  sb::EnergyBalance energy() const override;
  void write_fields(unsigned int index) override;
  unsigned int fields_written() const override {
    return static_cast<unsigned int>(pvd_records_.size());
  }
  bool stop_requested() override;
  bool writes_files() const override { return rank_ == 0; }
  nlohmann::json summary(double loop_seconds) const override;
  unsigned int closed_pairs() const override { return closed_pairs_; }
  double impact_force() const override { return has_contact_ ? contact_.flyer_force() : 0.0; }
  double impact_area() const override { return has_contact_ ? contact_.flyer_face_area() : 0.0; }
  void set_energy_weight(std::function<double(const dealii::Point<3>&)> weight) override {
    energy_weight_ = std::move(weight);
  }
  void limit_time_step(double dt) override { dt_ = std::min(dt_, dt); }
  void set_following_time_step(double dt) override {
    if (!(dt > 0 && dt <= dt_ * (1 + 1e-12)))
      throw std::logic_error(
          fmt::format("continuum: following step {} s is not in (0, {}]", dt, dt_));
    following_dt_ = std::min(dt, dt_);
  }
  void change_velocity(const std::function<void(Vector&)>& change) override {
    change(v_);
    rollers_.project(v_);
  }
  const Vector& lumped_mass() const override { return mass_; }
  const Vector& displacement() const override { return u_; }
  const NodeTable& node_table() const override { return nodes_; }

  const dealii::DoFHandler<3>& dof_handler() const override { return dof_handler_; }
  const dealii::Mapping<3>& mapping() const override { return mapping_; }
  MaterialModel& model() override { return model_; }
  void initialize_vector(Vector& v) const override { op_.initialize_dof_vector(v); }
  std::size_t memory_bytes() const override {
    return op_.matrix_free().memory_consumption() + model_.state_bytes();
  }

private:
  void make_grid(const sb::Mesh& mesh);
  void compute_lumped_mass();
  void choose_time_step();
  double estimate_omega_max();
  void set_initial_velocity();
  /// Forces at u_n, then v(n-1/2) -> v(n+1/2) (a half step at n = 0); what `out` asks is kept.
  void force_and_kick(const StepOutputs& out);
  /// Throws logic_error unless this step kept its stresses and v(n-1/2) (StepOutputs asked).
  void require_kept_outputs(const char* what) const {
    const long n = static_cast<long>(n_);
    if (recorded_stress_step_ != n || kept_velocity_step_ != n)
      throw std::logic_error(std::string("continuum: ") + what +
                             " asked at a step whose outputs were not kept");
  }
  [[noreturn]] void report_instability(unsigned long step, double time) const;
  double max_node_speed() const;          // |v| of the fastest node whose DoFs this rank owns, m/s
  std::vector<unsigned int> owned_nodes_; // indices into nodes_ of the nodes this rank owns

  const sb::Scene scene_; // a copy: the solver may outlive the caller's scene
  SolverOptions opt_;
  MPI_Comm comm_;
  unsigned int rank_;
  std::unique_ptr<dealii::Triangulation<3>> tria_;
  dealii::MappingQ1<3> mapping_;
  dealii::FESystem<3> fe_;
  dealii::DoFHandler<3> dof_handler_;
  std::vector<std::string> body_names_;
  std::vector<dealii::types::boundary_id> roller_ids_;
  int flyer_body_ = -1;
  std::function<double(const dealii::Point<3>&)> energy_weight_; // a coupling's overlap, or none
  MaterialModel model_;
  InternalForceOperator<degree> op_;
  NodeTable nodes_;
  RollerConstraints rollers_;
  SurfaceContact contact_;
  bool has_contact_ = false;
  GaugeSet gauges_;
  Vector u_, v_, r_, mass_, inv_mass_, scratch_;
  double dt_ = 0, dt_cell_ = 0, stable_dt_ = 0, stiffening_ = 1, h_min_ = 0, c_max_ = 0,
         viscous_work_ = 0;
  double contact_dissipated_ = 0; // -(work of the contact forces), through step n
  double contact_pending_ = 0;    // the part of it that belongs to the interval after t_n
  double setup_seconds_ = 0;
  unsigned long n_ = 0; // the step reached
  // t = time_at_change_ + (n - step_at_change_) dt: the step changes only when a coupled run's
  // lattice lowers it (set_following_time_step), so a plain run's times are n dt exactly.
  double time_at_change_ = 0;
  unsigned long step_at_change_ = 0;
  double following_dt_ = 0;        // the step after the next (0: dt_)
  Vector v_before_;                // v(n-1/2), kept when the step's outputs need it
  long kept_velocity_step_ = -1;   // the step v_before_ belongs to
  long recorded_stress_step_ = -1; // the step the recorded quadrature stresses belong to
  double max_speed_ = 0;           // fastest node at the samples, this rank, m/s
  unsigned int closed_pairs_ = 0;
  std::vector<std::pair<double, std::string>> pvd_records_;
};

template <int degree> void ExplicitSolver<degree>::make_grid(const sb::Mesh& mesh) {
  body_names_.clear();
  for (const auto& b : mesh.bodies)
    body_names_.push_back(b.name);
  flyer_body_ = mesh.body_index(scene_.flyer);
  roller_ids_.clear();
  for (const auto& name : scene_.roller_surfaces) {
    const int s = mesh.surface_index(name);
    if (s < 0)
      throw sb::InputError(fmt::format("boundary.rollers: surface '{}' is not a physical surface "
                                       "of {}",
                                       name, scene_.geometry.string()));
    roller_ids_.push_back(boundary_id_of_surface(s));
  }
  const std::set<std::string> separate{scene_.flyer};
  if (dealii::Utilities::MPI::n_mpi_processes(comm_) == 1) {
    tria_ = std::make_unique<dealii::Triangulation<3>>();
    make_triangulation(mesh, separate, *tria_, opt_.cache_dir);
    return;
  }
  // Every rank builds the serial mesh (cheap at these sizes), METIS partitions it, and each rank
  // keeps its part plus one layer of ghosts.
  dealii::Triangulation<3> serial;
  make_triangulation(mesh, separate, serial, opt_.cache_dir);
  dealii::GridTools::partition_triangulation(dealii::Utilities::MPI::n_mpi_processes(comm_),
                                             serial);
  const auto description =
      dealii::TriangulationDescription::Utilities::create_description_from_triangulation(serial,
                                                                                         comm_);
  auto tria = std::make_unique<dealii::parallel::fullydistributed::Triangulation<3>>(comm_);
  tria->create_triangulation(description);
  tria_ = std::move(tria);
}

template <int degree> void ExplicitSolver<degree>::compute_lumped_mass() {
  // Gauss-Lobatto quadrature at the Gauss-Lobatto support points: phi_i(x_q) = delta_iq, so the
  // mass matrix is diagonal by construction, M_ii = rho JxW_i (row-sum lumping gives the same).
  dealii::FEValues<3> fv(mapping_, fe_, dealii::QGaussLobatto<3>(degree + 1),
                         dealii::update_values | dealii::update_JxW_values);
  std::vector<dealii::types::global_dof_index> dofs(fe_.dofs_per_cell);
  mass_ = 0;
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    cell->get_dof_indices(dofs);
    const double rho =
        model_.density(cell->material_id()) * model_.cell_weight(cell->active_cell_index());
    for (unsigned int i = 0; i < fe_.dofs_per_cell; ++i) {
      const unsigned int c = fe_.system_to_component_index(i).first;
      double m = 0;
      for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
        m += rho * fv.shape_value_component(i, q, c) * fv.JxW(q);
      mass_(dofs[i]) += m;
    }
  }
  mass_.compress(dealii::VectorOperation::add);
  for (const auto i : mass_.locally_owned_elements()) {
    if (!(mass_(i) > 0))
      throw sb::RunError(
          fmt::format("continuum: lumped mass of DoF {} is {} (degenerate cell?)", i, mass_(i)));
    inv_mass_(i) = 1.0 / mass_(i);
  }
}

template <int degree> void ExplicitSolver<degree>::choose_time_step() {
  double ratio = std::numeric_limits<double>::max(), h = ratio, c = 0;
  for (const auto& cell : tria_->active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    // Characteristic length V / A_max (the cell's thickness across its largest face), per node
    // spacing: unlike the shortest edge it is not fooled by one short edge of a skewed hex.
    double a_max = 0;
    for (const unsigned int f : cell->face_indices())
      a_max = std::max(a_max, cell->face(f)->measure());
    const double hc = cell->measure() / a_max / degree;
    const double cc = model_.wave_speed(cell->material_id());
    ratio = std::min(ratio, hc / cc);
    h = std::min(h, hc);
    c = std::max(c, cc);
  }
  ratio = dealii::Utilities::MPI::min(ratio, comm_);
  h_min_ = dealii::Utilities::MPI::min(h, comm_) * degree;
  c_max_ = dealii::Utilities::MPI::max(c, comm_);
  dt_cell_ = ratio;
}

template <int degree> double ExplicitSolver<degree>::estimate_omega_max() {
  // K is applied through the force routine at a displacement amplitude small enough (strain
  // ~1e-9) that every law is in its elastic range, with the viscosity off; the result is scaled
  // back, so the Lanczos vectors can have any norm.
  Vector x(u_), zero(u_);
  zero = 0;
  for (const auto i : x.locally_owned_elements())
    x(i) = std::sin(0.7 * double(i) + 0.3) + 0.5 * std::cos(1.3 * double(i));
  rollers_.project(x);
  const double amplitude = 1e-9 * h_min_;
  ForceOptions lin;
  lin.viscosity = false;
  const auto stiffness = [&](const Vector& q, Vector& y) {
    const double scale = amplitude / q.linfty_norm();
    scratch_.equ(scale, q);
    op_.apply(scratch_, zero, y, lin);
    y /= scale;
    rollers_.project(y);
  };
  return std::sqrt(std::max(lanczos_lambda_max(stiffness, mass_, inv_mass_, x), 0.0));
}

template <int degree> void ExplicitSolver<degree>::set_initial_velocity() {
  v_ = 0;
  const auto& owned = dof_handler_.locally_owned_dofs();
  for (const auto& node : nodes_.nodes()) {
    const auto& name = body_names_.at(node.body);
    for (const auto& b : scene_.bodies)
      if (b.name == name)
        for (unsigned int c = 0; c < 3; ++c)
          if (owned.is_element(node.dofs[c])) v_(node.dofs[c]) = b.initial_velocity[c];
  }
  rollers_.project(v_);
}

template <int degree> void ExplicitSolver<degree>::setup(const sb::Mesh& mesh) {
  const auto t0 = Clock::now();
  make_grid(mesh);
  dof_handler_.reinit(*tria_);
  dof_handler_.distribute_dofs(fe_);
  model_.build(scene_, body_names_, *tria_, degree, InternalForceOperator<degree>::n_q_points);
  if (energy_weight_) {
    std::vector<double> w(tria_->n_active_cells(), 1.0);
    for (const auto& cell : tria_->active_cell_iterators()) {
      if (cell->is_artificial()) continue;
      const double x = energy_weight_(cell->center());
      if (!(x > 0 && x <= 1))
        throw sb::RunError(fmt::format("continuum: energy weight {} outside (0, 1] at the cell "
                                       "centred at ({:.4g}, {:.4g}, {:.4g}) mm",
                                       x, cell->center()[0] * 1e3, cell->center()[1] * 1e3,
                                       cell->center()[2] * 1e3));
      w[cell->active_cell_index()] = x;
    }
    model_.set_cell_weights(std::move(w));
  }
  op_.reinit(mapping_, dof_handler_, model_);
  for (Vector* v : {&u_, &v_, &r_, &mass_, &inv_mass_, &scratch_, &v_before_})
    op_.initialize_dof_vector(*v);
  nodes_.build(mapping_, dof_handler_);
  // The nodes this rank owns (a node's components share one owner), for max_node_speed.
  owned_nodes_.clear();
  for (unsigned int n = 0; n < nodes_.nodes().size(); ++n)
    if (u_.locally_owned_elements().is_element(nodes_.nodes()[n].dofs[0]))
      owned_nodes_.push_back(n);
  compute_lumped_mass();
  rollers_.build(nodes_, mapping_, dof_handler_, roller_ids_);
  choose_time_step();
  has_contact_ = flyer_body_ >= 0 && body_names_.size() > 1;
  if (has_contact_)
    contact_.build(nodes_, mapping_, dof_handler_, flyer_body_, mass_, h_min_, comm_);
  // The step is cfl times the smaller of two estimates of the critical step: the cells' h/c
  // (what LS-DYNA's TSSFAC scales) and the assembled system's 2/omega_max. On degree-1 meshes
  // h/c is the smaller one; for degree 2 the node spacing h/2 over c overestimates the critical
  // step (the lumped Q2 mass puts little mass on the vertices), and 2/omega_max decides.
  const double omega = estimate_omega_max();
  stable_dt_ = omega > 0 ? 2.0 / omega : std::numeric_limits<double>::infinity();
  // Both estimates are taken at the reference state; a law that stiffens under compression (the
  // Hugoniot stiffening) reports how much, and the step shrinks by the square root of it.
  stiffening_ = model_.tangent_ratio();
  dt_ = scene_.continuum.cfl * std::min(dt_cell_, stable_dt_) / std::sqrt(stiffening_);
  // Lanczos approaches omega_max from below: 5 % of margin for what it has not found yet.
  if (dt_ > kLanczosMargin * stable_dt_)
    throw sb::InputError(fmt::format(
        "continuum.cfl = {}: dt = {:.4g} s is above the stable limit ({} x 2/omega_max = "
        "{:.4g} s, omega_max by Lanczos); use continuum.cfl <= {}",
        scene_.continuum.cfl, dt_, kLanczosMargin, kLanczosMargin * stable_dt_,
        std::floor(1e3 * kLanczosMargin * stable_dt_ / std::min(dt_cell_, stable_dt_)) / 1e3));
  gauges_.build(
      mapping_, dof_handler_, scene_.gauges,
      [this](unsigned int body) { return model_.density(body) * model_.wave_speed(body); }, comm_);
  set_initial_velocity();
  u_ = 0;
  setup_seconds_ = seconds_since(t0);
  if (opt_.progress && rank_ == 0)
    std::fprintf(
        stderr,
        "continuum: %u cells, %llu DoFs, degree %d; dt = %.4g s = cfl %.3g x min(h/c "
        "= %.4g s, 2/omega_max = %.4g s) / sqrt(stiffening %.3g); %zu contact constraints (up to "
        "%zu target nodes "
        "each, %zu flyer nodes free), %zu roller nodes; %u thread(s), %u rank(s)\n",
        tria_->n_global_active_cells(), static_cast<unsigned long long>(dof_handler_.n_dofs()),
        degree, dt_, scene_.continuum.cfl, dt_cell_, stable_dt_, stiffening_,
        has_contact_ ? contact_.n_pairs() : 0, has_contact_ ? contact_.max_target_nodes() : 0,
        has_contact_ ? contact_.n_free_flyer_nodes() : 0, rollers_.n_nodes(),
        dealii::MultithreadInfo::n_threads(), dealii::Utilities::MPI::n_mpi_processes(comm_));
}

template <int degree>
SurfaceContact::Work ExplicitSolver<degree>::apply(const Vector& u, const Vector& v, Vector& r,
                                                   const ForceOptions& opt) {
  op_.apply(u, v, r, opt);
  r *= -1.0;
  if (!has_contact_) return {};
  return contact_.add_forces(u, v, r, opt.dt, opt.velocity_step > 0 ? opt.velocity_step : opt.dt);
}

template <int degree> sb::EnergyBalance ExplicitSolver<degree>::energy() const {
  if (kept_velocity_step_ != static_cast<long>(n_))
    throw std::logic_error("continuum: energy asked at a step whose v(n-1/2) was not kept");
  sb::EnergyBalance e;
  double ke = 0;
  for (const auto i : v_.locally_owned_elements())
    ke += 0.5 * mass_(i) * v_before_(i) * v_(i);
  const LawEnergy law = op_.energy(u_);
  e.kinetic = dealii::Utilities::MPI::sum(ke, comm_);
  e.stored = dealii::Utilities::MPI::sum(law.stored, comm_);
  e.dissipated = dealii::Utilities::MPI::sum(law.dissipated, comm_);
  e.numerical = viscous_work_;
  // H_n = 1/2 v_{n-1/2}.M v_{n+1/2} + W(u_n) changes by 1/2 dt v_{n+1/2}.(f_n + f_{n+1}) over
  // [t_n, t_{n+1}], so at t_n the contact's share of f_n's work after t_n is not yet spent.
  e.contact = contact_dissipated_ - contact_pending_;
  return e;
}

template <int degree> double ExplicitSolver<degree>::max_node_speed() const {
  double v2 = 0;
  for (const unsigned int n : owned_nodes_) {
    double s = 0;
    for (const auto dof : nodes_.nodes()[n].dofs)
      s += v_(dof) * v_(dof);
    v2 = std::max(v2, s);
  }
  return std::sqrt(v2);
}

template <int degree>
void ExplicitSolver<degree>::report_instability(unsigned long step, double time) const {
  std::array<double, 5> worst{-1, 0, 0, 0, -1}; // |v|, x, y, z, body
  for (const auto i : v_.locally_owned_elements()) {
    const double a = std::isfinite(v_(i)) ? std::abs(v_(i)) : std::numeric_limits<double>::max();
    if (a > worst[0]) {
      const long n = nodes_.node_of_dof(i);
      worst = {a, 0, 0, 0, -1};
      if (n >= 0) {
        for (int d = 0; d < 3; ++d)
          worst[d + 1] = nodes_.nodes()[n].position[d];
        worst[4] = nodes_.nodes()[n].body;
      }
    }
  }
  for (const auto& w : dealii::Utilities::MPI::all_gather(comm_, worst))
    if (w[0] > worst[0]) worst = w;
  const std::string speed = worst[0] == std::numeric_limits<double>::max()
                                ? std::string("a non-finite velocity")
                                : fmt::format("velocity {:.3g} m/s", worst[0]);
  const std::string body =
      worst[4] >= 0 ? fmt::format(" in body '{}'", body_names_.at(static_cast<unsigned>(worst[4])))
                    : std::string();
  // The advice follows what was measured: on the headline at degree 2 cfl 0.9 and 0.8 stop at
  // the same time (7.67 us, the flyer's rim), which a time-step instability would not.
  throw sb::RunError(fmt::format(
      "continuum: unstable at step {} (t = {:.6g} s): {} at ({:.4g}, {:.4g}, {:.4g}) m{} (limit "
      "10 x max wave speed = {:.3g} m/s); if a lower continuum.cfl (now {}) does not move the "
      "failure time, the cause is the body's law or mesh, not the step",
      step, time, speed, worst[1], worst[2], worst[3], body, 10 * c_max_, scene_.continuum.cfl));
}

template <int degree> void ExplicitSolver<degree>::write_fields(unsigned int index) {
  if (opt_.out_dir.empty()) return;
  require_kept_outputs("fields");
  const double time = this->time();
  const auto dir = opt_.out_dir / "fields";
  if (rank_ == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(comm_);
  dealii::DataOut<3> data_out;
  data_out.attach_dof_handler(dof_handler_);
  const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> vector(
      3, dealii::DataComponentInterpretation::component_is_part_of_vector);
  // u_n with v(n-1/2), the velocity the force at u_n was computed with.
  u_.update_ghost_values();
  v_before_.update_ghost_values();
  data_out.add_data_vector(u_, std::vector<std::string>(3, "displacement"),
                           dealii::DataOut<3>::type_dof_data, vector);
  data_out.add_data_vector(v_before_, std::vector<std::string>(3, "velocity"),
                           dealii::DataOut<3>::type_dof_data, vector);
  const char* names[] = {"stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_xz",
                         "stress_yz", "pressure",  "damage",    "material"};
  std::vector<dealii::Vector<float>> cell_data(9, dealii::Vector<float>(tria_->n_active_cells()));
  for (const auto& cell : tria_->active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const unsigned int c = cell->active_cell_index();
    const auto& s = model_.recorded_stress()[model_.record_slots()[c]];
    for (int k = 0; k < 6; ++k)
      cell_data[k][c] = s[k];
    cell_data[6][c] = -(s[0] + s[1] + s[2]) / 3.0;
    cell_data[7][c] = model_.recorded_damage()[model_.record_slots()[c]];
    cell_data[8][c] = cell->material_id();
  }
  for (int k = 0; k < 9; ++k)
    data_out.add_data_vector(cell_data[k], names[k], dealii::DataOut<3>::type_cell_data);
  data_out.build_patches(mapping_, degree);
  const std::string pvtu =
      data_out.write_vtu_with_pvtu_record(dir.string() + "/", "continuum", index, comm_, 4, 0);
  u_.zero_out_ghost_values();
  v_before_.zero_out_ghost_values();
  pvd_records_.emplace_back(time, pvtu);
  if (rank_ == 0) {
    std::ofstream pvd(dir / "continuum.pvd");
    dealii::DataOutBase::write_pvd_record(pvd, pvd_records_);
  }
}

template <int degree> void ExplicitSolver<degree>::setup() {
  const auto t0 = Clock::now();
  const sb::Mesh mesh =
      sb::generate_mesh(scene_.geometry, scene_.geometry_parameters, scene_.continuum.mesh_size,
                        sb::MeshKind::hexahedral, opt_.cache_dir);
  const double meshing = seconds_since(t0);
  setup(mesh);
  setup_seconds_ += meshing;
}

template <int degree> void ExplicitSolver<degree>::force_and_kick(const StepOutputs& out) {
  const double dt = dt_, t = time();
  ForceOptions fo;
  fo.time = t;
  fo.dt = dt;
  fo.commit = true;
  fo.record_stress = out.gauges || out.fields;
  // The kick from v(n-1/2) to v(n+1/2) spans half of each step around t_n (a half step at n = 0).
  const double following = following_dt_ > 0 ? following_dt_ : dt;
  fo.velocity_step = n_ == 0 ? 0.5 * dt : 0.5 * (dt + following);
  fo.rate_from_history = n_ > 0; // step 0 stores tr eps(u_0) for it
  const SurfaceContact::Work contact_work = apply(u_, v_, r_, fo);
  const double q_power = dealii::Utilities::MPI::sum(op_.viscous_power(), comm_);
  if (fo.record_stress) recorded_stress_step_ = static_cast<long>(n_);
  // Leapfrog update of the velocity; the kinetic energy's product form, the gauges and the
  // fields need v_{n-1/2} beside v_{n+1/2}.
  if (out.energy || out.gauges || out.fields) {
    v_before_ = v_;
    kept_velocity_step_ = static_cast<long>(n_);
  }
  r_.scale(inv_mass_);
  rollers_.project(r_);
  v_.add(fo.velocity_step, r_);
  viscous_work_ += q_power * dt;
  contact_dissipated_ -= contact_work.before + contact_work.after;
  contact_pending_ = -contact_work.after;
  closed_pairs_ = contact_work.closed;
  const double vmax = v_.linfty_norm();
  if (!std::isfinite(vmax) || vmax > 10 * c_max_) report_instability(n_, t);
}

template <int degree> void ExplicitSolver<degree>::start(const StepOutputs& at_start) {
  n_ = 0;
  time_at_change_ = 0;
  step_at_change_ = 0;
  viscous_work_ = 0;
  contact_dissipated_ = 0;
  contact_pending_ = 0;
  max_speed_ = 0;
  force_and_kick(at_start);
}

template <int degree> void ExplicitSolver<degree>::step(const StepOutputs& at_end) {
  u_.add(dt_, v_);
  ++n_;
  force_and_kick(at_end);
  if (following_dt_ > 0 && following_dt_ != dt_) {
    time_at_change_ = time();
    step_at_change_ = n_;
    dt_ = following_dt_;
  }
}

template <int degree> bool ExplicitSolver<degree>::stop_requested() {
  // Every rank together (any rank's signal counts), every kInterruptCheckInterval steps.
  return n_ % kInterruptCheckInterval == 0 &&
         dealii::Utilities::MPI::max(sb::interrupt_requested() ? 1 : 0, comm_) > 0;
}

template <int degree> std::vector<std::string> ExplicitSolver<degree>::gauge_names() const {
  std::vector<std::string> names;
  for (const auto& g : scene_.gauges)
    names.push_back(g.name);
  return names;
}

template <int degree> void ExplicitSolver<degree>::sample(std::vector<double>& values) {
  // The instability check ran in the step; the gauges read the stresses its force pass recorded.
  require_kept_outputs("gauges");
  max_speed_ = std::max(max_speed_, max_node_speed());
  values = gauges_.read(model_.recorded_stress(), model_.record_slots(), v_before_, v_);
}

template <int degree> nlohmann::json ExplicitSolver<degree>::summary(double) const {
  nlohmann::json s;
  s["cells"] = tria_->n_global_active_cells();
  s["dofs"] = dof_handler_.n_dofs();
  s["degree"] = degree;
  s["mesh_size_m"] = scene_.continuum.mesh_size;
  s["cfl"] = scene_.continuum.cfl;
  s["stiffening_ratio"] = stiffening_; // dt shrinks by its square root (Hugoniot stiffening)
  s["mpi_ranks"] = dealii::Utilities::MPI::n_mpi_processes(comm_);
  s["threads"] = opt_.threads;
  s["contact_pairs"] = has_contact_ ? contact_.n_pairs() : 0;
  s["contact"] = "kinematic node-to-surface (forward-increment Lagrange multipliers, projected "
                 "Gauss-Seidel)";
  s["contact_free_flyer_nodes"] = has_contact_ ? contact_.n_free_flyer_nodes() : 0;
  s["contact_max_target_nodes"] = has_contact_ ? contact_.max_target_nodes() : 0;
  s["contact_reduced_mass_kg"] = has_contact_ ? contact_.reduced_mass() : 0.0;
  s["viscosity"] = model_.viscosity().on;
  for (unsigned int b = 0; b < body_names_.size(); ++b)
    s["laws"][body_names_[b]] = model_.law_name(b);
  return s;
}

} // namespace

std::unique_ptr<Solver> make_solver(const sb::Scene& scene, const SolverOptions& options) {
  switch (scene.continuum.degree) {
  case 1:
    return std::make_unique<ExplicitSolver<1>>(scene, options);
  case 2:
    return std::make_unique<ExplicitSolver<2>>(scene, options);
  default:
    throw sb::InputError(
        fmt::format("continuum.degree = {}: only 1 and 2 are built", scene.continuum.degree));
  }
}

} // namespace sb::continuum
