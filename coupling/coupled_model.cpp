#include "coupling/coupled_model.hpp"

#include "continuum/continuum_run.hpp"
#include "continuum/explicit_solver.hpp"
#include "continuum/point_ties.hpp"
#include "lattice/lattice_model.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/geometry/mesh_region.hpp"
#include "workbench/output/vtk_output.hpp"
#include "workbench/run/progress.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace sb::coupling {

namespace {
// Particles this close below the overlap's start (on its plane, to round-off) are tied too.
double tie_tolerance(const Scene& s) {
  return 1e-9 * s.lattice.particle_size;
}
} // namespace

CoupledModel::CoupledModel(const Scene& scene, std::filesystem::path cache_dir, int threads,
                           std::filesystem::path out_dir, bool progress)
    : scene_(scene), cache_dir_(std::move(cache_dir)), out_dir_(std::move(out_dir)),
      threads_(std::max(1, threads)), progress_(progress) {}

CoupledModel::~CoupledModel() = default;

void CoupledModel::setup() {
  const auto t0 = Clock::now();
  if (!scene_.coupling)
    throw InputError(fmt::format("{}: --method coupled needs a [coupling] table in the case",
                                 scene_.case_file.string()));
  const CouplingSettings& c = *scene_.coupling;
  const OverlapWeight w{c.interface_z, c.overlap_end_z};
  weight_ = w;

  // Each gauge to the side that carries the larger share of the energy at its plane.
  Scene lattice_scene = scene_, continuum_scene = scene_;
  lattice_scene.gauges.clear();
  continuum_scene.gauges.clear();
  for (const auto& g : scene_.gauges) {
    const bool lattice_side = w.continuum(g.plane.center[2]) <= 0.5;
    auto& list = lattice_side ? lattice_scene.gauges : continuum_scene.gauges;
    gauge_names_.push_back(g.name);
    gauge_side_.push_back(lattice_side ? 0 : 1);
    gauge_index_.push_back(static_cast<int>(list.size()));
    list.push_back(g);
  }

  lattice_ = std::make_unique<lattice::LatticeModel>(
      lattice_scene, cache_dir_, threads_, out_dir_, progress_,
      lattice::LatticeRegion{c.overlap_end_z, w.z_begin - tie_tolerance(scene_),
                             [w](const Vec3& x) { return w.lattice(x[2]); }});
  lattice_->setup();

  const Mesh hexes =
      cells_above(generate_mesh(scene_.geometry, scene_.geometry_parameters,
                                scene_.continuum.mesh_size, MeshKind::hexahedral, cache_dir_),
                  c.interface_z);
  auto& bodies = continuum_scene.bodies;
  bodies.erase(std::remove_if(bodies.begin(), bodies.end(),
                              [&](const Body& b) { return hexes.body_index(b.name) < 0; }),
               bodies.end());
  continuum_ = continuum::solver_for(continuum_scene, {out_dir_, cache_dir_, threads_, progress_});
  continuum_->set_energy_weight([w](const dealii::Point<3>& p) { return w.continuum(p[2]); });
  continuum_->setup(hexes);

  // One step for both, the smaller of the two; the continuum follows when contact lowers the
  // lattice's.
  const double dt = std::min(lattice_->dt(), continuum_->dt());
  lattice_->solver().limit_time_step(dt);
  continuum_->limit_time_step(dt);
  build_ties();
  lattice_->solver().set_velocity_hook([this](std::vector<double>& v) { project(v); });

  for (const auto& s : lattice_->warnings())
    warnings_.push_back("lattice region: " + s);
  for (const auto& s : continuum_->warnings())
    warnings_.push_back("continuum region: " + s);
  if (untied_overlap_particles_ > 0)
    warnings_.push_back(fmt::format("{} lattice particles in the overlap lie outside the "
                                    "continuum's cells and are not tied",
                                    untied_overlap_particles_));
  setup_seconds_ = seconds_since(t0);
  if (progress_)
    fmt::print(stderr,
               "coupled: {} ties to {} continuum nodes across z = {:.4g} .. {:.4g} mm; dt = "
               "{:.4g} ns for both sides (the lattice's, lowered in contact)\n",
               constraint_->size(), tied_node_dofs_.size(), w.z_begin * 1e3, w.z_end * 1e3,
               lattice_->dt() * 1e9);
}

void CoupledModel::build_ties() {
  const auto& L = lattice_->solver().lattice();
  const auto& X = L.particles.position;
  const double tol = tie_tolerance(scene_);
  std::vector<std::size_t> candidates;
  std::vector<dealii::Point<3>> points;
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    if (X[3 * p + 2] >= weight_.z_begin - tol) {
      candidates.push_back(p);
      points.emplace_back(X[3 * p], X[3 * p + 1], X[3 * p + 2]);
    }
  // Half a cell of reach: the lattice's nodes on a curved side lie on chords of their own,
  // up to a fraction of a cell outside the hexahedra's (the headline's rim: 993 of its overlap
  // particles without it).
  const auto found = continuum::point_weights(continuum_->mapping(), continuum_->dof_handler(),
                                              continuum_->node_table(), points, 0.5);
  const auto& nodes = continuum_->node_table().nodes();
  std::map<long, std::size_t> slot_of_node;
  std::vector<Tie> ties;
  std::vector<double> lattice_mass, continuum_mass;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!found[i].found) {
      if (points[i][2] > weight_.z_begin + tol) ++untied_overlap_particles_;
      continue;
    }
    Tie t;
    t.particle = tied_particles_.size();
    tied_particles_.push_back(candidates[i]);
    lattice_mass.push_back(L.particles.mass[candidates[i]]);
    for (std::size_t k = 0; k < found[i].nodes.size(); ++k) {
      const long node = found[i].nodes[k];
      const auto [it, added] = slot_of_node.emplace(node, tied_node_dofs_.size());
      if (added) {
        const auto& dofs = nodes[static_cast<std::size_t>(node)].dofs;
        // Local positions in the continuum's vectors (all of them share one partitioner).
        const auto& part = *continuum_->displacement().get_partitioner();
        tied_node_dofs_.push_back({part.global_to_local(dofs[0]), part.global_to_local(dofs[1]),
                                   part.global_to_local(dofs[2])});
        continuum_mass.push_back(
            continuum_->lumped_mass().local_element(tied_node_dofs_.back()[0]));
      }
      t.nodes.push_back(it->second);
      t.weights.push_back(found[i].weights[k]);
    }
    ties.push_back(std::move(t));
  }
  if (ties.empty())
    throw InputError(fmt::format("{}: coupling: no lattice particle of the overlap z = {:.4g} .. "
                                 "{:.4g} mm lies in a continuum cell",
                                 scene_.case_file.string(), weight_.z_begin * 1e3,
                                 weight_.z_end * 1e3));
  constraint_ =
      std::make_unique<BridgingConstraint>(std::move(ties), lattice_mass, continuum_mass, 3);
  lattice_values_.assign(3 * tied_particles_.size(), 0.0);
  continuum_values_.assign(3 * tied_node_dofs_.size(), 0.0);
}

void CoupledModel::project(std::vector<double>& v) {
  const auto t0 = Clock::now();
  for (std::size_t t = 0; t < tied_particles_.size(); ++t)
    for (int a = 0; a < 3; ++a)
      lattice_values_[3 * t + a] = v[3 * tied_particles_[t] + a];
  continuum_->change_velocity([&](continuum::Solver::Vector& vc) {
    for (std::size_t s = 0; s < tied_node_dofs_.size(); ++s)
      for (int a = 0; a < 3; ++a)
        continuum_values_[3 * s + a] = vc.local_element(tied_node_dofs_[s][a]);
    constraint_->correct(lattice_values_, continuum_values_);
    for (std::size_t s = 0; s < tied_node_dofs_.size(); ++s)
      for (int a = 0; a < 3; ++a)
        vc.local_element(tied_node_dofs_[s][a]) = continuum_values_[3 * s + a];
  });
  for (std::size_t t = 0; t < tied_particles_.size(); ++t)
    for (int a = 0; a < 3; ++a)
      v[3 * tied_particles_[t] + a] = lattice_values_[3 * t + a];
  projection_seconds_ += seconds_since(t0);
}

double CoupledModel::tie_mismatch() const {
  const auto& u = lattice_->solver().displacement();
  const auto& uc = continuum_->displacement();
  for (std::size_t t = 0; t < tied_particles_.size(); ++t)
    for (int a = 0; a < 3; ++a)
      lattice_values_[3 * t + a] = u[3 * tied_particles_[t] + a];
  for (std::size_t s = 0; s < tied_node_dofs_.size(); ++s)
    for (int a = 0; a < 3; ++a)
      continuum_values_[3 * s + a] = uc.local_element(tied_node_dofs_[s][a]);
  return constraint_->mismatch(lattice_values_, continuum_values_);
}

void CoupledModel::start(const StepOutputs& at_start) {
  lattice_->start(at_start);
  continuum_->limit_time_step(lattice_->dt()); // a contact at t = 0 may have lowered it
  continuum_->start(at_start);
}

void CoupledModel::step(const StepOutputs& at_end) {
  const auto t0 = Clock::now();
  lattice_->step(at_end); // the projection runs inside, between its kick and its drift
  const auto t1 = Clock::now();
  // The lattice's forces at t(n+1) have chosen its next step; the continuum's kick at t(n+1)
  // spans half of the step just taken and half of that one.
  continuum_->set_following_time_step(lattice_->dt());
  continuum_->step(at_end);
  lattice_seconds_ += std::chrono::duration<double>(t1 - t0).count();
  continuum_seconds_ += seconds_since(t1);
}

double CoupledModel::time() const {
  return lattice_->time();
}
double CoupledModel::next_time() const {
  return lattice_->next_time();
}
double CoupledModel::dt() const {
  return lattice_->dt();
}
double CoupledModel::stable_dt() const {
  return std::min(lattice_->stable_dt(), continuum_->stable_dt());
}
long CoupledModel::steps() const {
  return lattice_->steps();
}
double CoupledModel::max_speed() const {
  return std::max(lattice_->max_speed(), continuum_->max_speed());
}

void CoupledModel::sample(std::vector<double>& values) {
  auto& side = side_values_;
  lattice_->sample(side[0]); // each checks its own side's stability first
  continuum_->sample(side[1]);
  values.resize(gauge_names_.size());
  for (std::size_t g = 0; g < gauge_names_.size(); ++g)
    values[g] = side[gauge_side_[g]][static_cast<std::size_t>(gauge_index_[g])];
}

double CoupledModel::impact_force() const {
  return lattice_->impact_force();
}

double CoupledModel::impact_area() const {
  return lattice_->impact_area();
}

sb::EnergyBalance CoupledModel::energy() const {
  const sb::EnergyBalance a = lattice_->energy(), b = continuum_->energy();
  sb::EnergyBalance e;
  e.kinetic = a.kinetic + b.kinetic;
  e.stored = a.stored + b.stored;
  e.dissipated = a.dissipated + b.dissipated;
  e.numerical = a.numerical + b.numerical;
  e.contact = a.contact + b.contact;
  return e;
}

void CoupledModel::write_fields(unsigned int index) {
  if (out_dir_.empty()) return;
  lattice_->write_fields(index);
  continuum_->write_fields(index);
  // Both regions as the parts of one series (their own .pvd files list each alone): the
  // overlap is where the particles and the cells coincide.
  snapshots_.push_back({time(),
                        {fmt::format("fields/lattice_{:04d}.vtu", fields_written_),
                         fmt::format("fields/continuum_{:04d}.pvtu", fields_written_)}});
  write_pvd(out_dir_ / "coupled.pvd", snapshots_);
  ++fields_written_;
}

nlohmann::json CoupledModel::summary(double loop_seconds) const {
  nlohmann::json s;
  s["lattice"] = lattice_->summary(loop_seconds);
  s["continuum"] = continuum_->summary(loop_seconds);
  s["coupling"] = {{"method", enum_name(scene_.coupling->method)},
                   {"overlap_begin_z_m", weight_.z_begin},
                   {"overlap_end_z_m", weight_.z_end},
                   {"ties", constraint_->size()},
                   {"tied_nodes", tied_node_dofs_.size()},
                   {"untied_overlap_particles", untied_overlap_particles_},
                   {"tie_mismatch_m", tie_mismatch()},
                   {"projection_time_s", projection_seconds_},
                   {"lattice_step_time_s", lattice_seconds_ - projection_seconds_},
                   {"continuum_step_time_s", continuum_seconds_},
                   {"gauge_sides", nlohmann::json::object()}};
  for (std::size_t g = 0; g < gauge_names_.size(); ++g)
    s["coupling"]["gauge_sides"][gauge_names_[g]] = gauge_side_[g] == 0 ? "lattice" : "continuum";
  return s;
}

} // namespace sb::coupling
