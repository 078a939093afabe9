#include "lattice/lattice_model.hpp"

#include "lattice/energy_weights.hpp"
#include "lattice/lattice_checks.hpp"
#include "lattice/lattice_summary.hpp"
#include "workbench/base/vec3.hpp"
#include "workbench/run/progress.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace sb::lattice {

namespace {
/// Area of the boundary faces of component c whose reference outward normal faces +z (within
/// 8 degrees), m^2: the flyer's impact face.
double facing_area(const Lattice& L, int c) {
  double area = 0;
  const auto& F = L.boundary;
  const auto& X = L.particles.position;
  for (std::size_t f = 0; f < F.size(); ++f) {
    const int* v = &F.vertex[3 * f];
    if (F.normal[3 * f + 2] < 0.99 || L.particles.component[v[0]] != c) continue;
    const auto at = [&](int p) { return Vec3{X[3 * p], X[3 * p + 1], X[3 * p + 2]}; };
    area += 0.5 * norm(cross(sub(at(v[1]), at(v[0])), sub(at(v[2]), at(v[0]))));
  }
  return area;
}
} // namespace

LatticeModel::LatticeModel(const Scene& scene, std::filesystem::path cache_dir, int threads,
                           std::filesystem::path out_dir, bool progress,
                           std::optional<LatticeRegion> region)
    : scene_(scene), cache_dir_(std::move(cache_dir)), out_dir_(std::move(out_dir)),
      threads_(std::max(1, threads)), progress_(progress), region_(std::move(region)) {}

void LatticeModel::setup() {
  const auto t0 = Clock::now();
  SceneModel model = build_scene_model(
      scene_, cache_dir_, threads_, region_ ? std::optional<double>(region_->z_max) : std::nullopt);
  // The description (the measured elastic constants) is the material's, before any weighting.
  setup_json_ = describe_model(scene_, model, threads_);
  std::vector<double> bond_weight;
  if (region_) {
    bond_weight = apply_energy_weights(model.lattice, region_->weight);
    auto& B = model.lattice.bonds;
    const auto& X = model.lattice.particles.position;
    for (std::size_t b = 0; b < B.size(); ++b)
      if (X[3 * B.i[b] + 2] >= region_->tied_z && X[3 * B.j[b] + 2] >= region_->tied_z) {
        const auto body = static_cast<std::size_t>(B.body[b]);
        const double kappa = model.relaxation_kappa[body];
        const auto [fn, fs] = model.spring_factors[body];
        B.kn[b] *= kappa / fn;
        B.ks[b] *= kappa / fs;
      }
    model.settings.single_pass_network = false; // the coupling hooks into the step
  }
  auto groups = make_bond_groups(model.lattice, model.laws, model.parameters);
  gauges_.emplace(model.lattice, model.gauges, model.gauge_slab, model.gauge_kind, bond_weight,
                  model.gauge_force);
  gauge_slab_ = model.gauge_slab;
  initial_velocity_ = std::move(model.initial_velocity);
  solver_ = std::make_unique<Solver>(std::move(model.lattice), std::move(groups),
                                     std::move(model.rollers), model.settings);
  solver_->record_bond_forces(gauges_->bonds()); // nothing else of the run reads bond forces
  const Lattice& L = solver_->lattice();
  const auto flyer = std::find(L.body_names.begin(), L.body_names.end(), scene_.flyer);
  if (solver_->settings().contact && solver_->contact().enabled() && flyer != L.body_names.end())
    for (std::size_t p = 0; p < L.particle_count(); ++p)
      if (L.particles.body[p] == flyer - L.body_names.begin()) {
        flyer_component_ = L.particles.component[p];
        impact_area_ = facing_area(L, flyer_component_);
        break;
      }
  snapshots_.emplace(out_dir_);
  warnings_ = run_length_warnings(scene_, *solver_);
  setup_seconds_ = seconds_since(t0);
  if (progress_) {
    const double critical = solver_->bound().dt_critical;
    const std::string step =
        scene_.lattice.time_step == TimeStepMode::measured
            ? fmt::format("measured critical step {:.4g} ns (Lanczos)", critical * 1e9)
            : fmt::format("Gershgorin bound {:.4g} ns", critical * 1e9);
    fmt::print(stderr,
               "lattice: {} particles, {} bonds, d = {:.4g} mm; dt = {:.4g} ns = {:.4g} x the "
               "{}{}; shear '{}', alpha '{}'\n",
               solver_->lattice().particle_count(), solver_->lattice().bond_count(),
               solver_->lattice().mean_bond_length() * 1e3, solver_->dt() * 1e9,
               solver_->dt() / critical, step,
               scene_.lattice.bond_viscosity > 0
                   ? fmt::format(" (bond dashpots at zeta = {})", scene_.lattice.bond_viscosity)
                   : "",
               enum_name(scene_.lattice.shear_form), enum_name(scene_.lattice.alpha_mode));
  }
}

void LatticeModel::start(const StepOutputs&) {
  solver_->start(initial_velocity_);
  std::vector<double>().swap(initial_velocity_); // 24 bytes per particle, not needed again
}

void LatticeModel::step(const StepOutputs&) {
  solver_->step();
}

void LatticeModel::sample(std::vector<double>& values) {
  // Throws with the particle's story before a NaN reaches a row.
  max_speed_ = std::max(max_speed_, solver_->check_stability());
  gauges_->evaluate(solver_->lattice(), solver_->bond_forces(), values, solver_->hstress());
}

double LatticeModel::impact_force() const {
  // The specimen pushes the flyer back, along -z.
  if (flyer_component_ < 0) return 0.0;
  const double f = solver_->contact().force_on(flyer_component_, 2);
  return f == 0 ? 0.0 : -f; // (no -0 in the file)
}

sb::EnergyBalance LatticeModel::energy() const {
  const EnergyBalance e = solver_->energy(); // the lattice's own terms
  sb::EnergyBalance b;
  b.kinetic = e.kinetic;
  b.stored = e.spring;
  b.dissipated = e.dissipated;
  b.numerical = e.damping;
  b.contact = e.contact;
  return b;
}

void LatticeModel::write_fields(unsigned int) {
  snapshots_->write(*solver_);
}

unsigned int LatticeModel::fields_written() const {
  return static_cast<unsigned int>(snapshots_->count());
}

nlohmann::json LatticeModel::description() const {
  nlohmann::json j = setup_json_;
  j["time_step"] = time_step_json(*solver_);
  j["steps_estimate"] = estimated_steps(scene_, *solver_);
  j["dt_in_contact_s"] = solver_->dt_in_flush_contact();
  j["warnings"] = warnings_;
  return j;
}

nlohmann::json LatticeModel::summary(double loop_seconds) const {
  const Solver& solver = *solver_;
  nlohmann::json s = setup_json_;
  s["threads"] = threads_;
  s["time_step"] = time_step_json(solver);
  const double updates = static_cast<double>(solver.steps()) * solver.lattice().bond_count();
  s["bond_updates_per_s"] = loop_seconds > 0 ? updates / loop_seconds : 0.0;
  std::size_t broken = 0;
  nlohmann::json broken_per_body = nlohmann::json::object();
  for (const auto& g : solver.groups()) {
    broken += g->broken_count();
    broken_per_body[solver.lattice().body_names[solver.lattice().bonds.body[g->begin()]]] =
        g->broken_count();
  }
  s["broken_bonds"] = broken;
  s["broken_bonds_per_body"] = broken_per_body;
  const double t_contact = solver.first_contact_time();
  s["contact"] = {{"first_contact_time_s",
                   t_contact >= 0 ? nlohmann::json(t_contact) : nlohmann::json(nullptr)},
                  {"stiffness_factor", scene_.lattice.contact_stiffness_factor},
                  {"rebuilds", solver.contact().rebuilds()},
                  {"active_at_end", solver.active_contacts()},
                  {"depth_m", solver.contact().depth()},
                  {"skin_m", solver.contact().skin()}};
  nlohmann::json gauge_setup = nlohmann::json::array();
  for (std::size_t g = 0; g < gauges_->size(); ++g)
    gauge_setup.push_back({{"name", gauges_->names()[g]},
                           {"bonds_cut", gauges_->bonds_cut(g)},
                           {"kind", enum_name(scene_.lattice.gauge_kind)},
                           {"force", enum_name(gauges_->force_read(solver.hstress()))},
                           {"slab_m", gauge_slab_}});
  s["gauge_setup"] = gauge_setup;
  return s;
}

} // namespace sb::lattice
