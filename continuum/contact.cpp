#include "continuum/contact.hpp"

#include "workbench/base/error.hpp"

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.templates.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>

#include <boost/serialization/vector.hpp>

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>

namespace sb::continuum {

namespace {

using dof_index = dealii::types::global_dof_index;

struct FlyerNode {
  double x = 0, y = 0, z = 0, mass = 0;
  dof_index dof = 0; // z component
  template <class Archive> void serialize(Archive& ar, const unsigned int) {
    ar& x& y& z& mass& dof;
  }
};

// A flyer node's point on a target face, found by the rank that owns the target cell.
struct Candidate {
  dof_index flyer_dof = 0;
  double gap0 = 0;
  std::vector<dof_index> dofs;
  std::vector<double> weights, masses;
  template <class Archive> void serialize(Archive& ar, const unsigned int) {
    ar& flyer_dof& gap0& dofs& weights& masses;
  }
};

/// The owned flyer nodes on boundary faces whose outward normal is +z.
std::vector<FlyerNode> flyer_front_nodes(const NodeTable& table, const dealii::Mapping<3>& mapping,
                                         const dealii::DoFHandler<3>& dof_handler,
                                         unsigned int flyer_body,
                                         const SurfaceContact::Vector& mass) {
  std::set<long> seen;
  std::vector<FlyerNode> out;
  const auto& owned = dof_handler.locally_owned_dofs();
  table.for_each_boundary_dof(
      mapping, dof_handler, 2,
      [&](const NodeTable::Cell& cell, unsigned int, const NodeTable::Normal& normal) {
        return cell->material_id() == flyer_body && normal[2] > 0.99;
      },
      [&](long n, dof_index dof, const NodeTable::Normal&, const NodeTable::Cell&) {
        if (!owned.is_element(dof) || n < 0 || !seen.insert(n).second) return;
        const auto& p = table.nodes()[n].position;
        out.push_back({p[0], p[1], p[2], mass[dof], dof});
      });
  return out;
}

/// The outward normal (not normalised) of boundary face f of a cell: deal.II's face vertex order
/// gives it up to the face's orientation flag; the cell's centre tells the side instead.
dealii::Tensor<1, 3> outward_normal(const NodeTable::Cell& cell, unsigned int f) {
  const auto a = cell->face(f)->vertex(1) - cell->face(f)->vertex(0);
  const auto b = cell->face(f)->vertex(2) - cell->face(f)->vertex(0);
  auto n = dealii::cross_product_3d(a, b);
  if ((cell->center() - cell->face(f)->center()) * n > 0) n = -n;
  return n;
}

struct TargetFace {
  NodeTable::Cell cell;
  double z = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0; // plane and bounding box, m
};

} // namespace

void SurfaceContact::build(const NodeTable& table, const dealii::Mapping<3>& mapping,
                           const dealii::DoFHandler<3>& dof_handler, unsigned int flyer_body,
                           const Vector& mass, double h_min, MPI_Comm comm) {
  comm_ = comm;
  constraints_.clear();
  nodes_.clear();
  Vector ghosted_mass(mass);
  ghosted_mass.update_ghost_values();

  // Every rank gets every flyer front node; each finds the ones in front of its own target faces.
  std::vector<FlyerNode> flyer;
  for (const auto& part : dealii::Utilities::MPI::all_gather(
           comm, flyer_front_nodes(table, mapping, dof_handler, flyer_body, mass)))
    flyer.insert(flyer.end(), part.begin(), part.end());
  std::sort(flyer.begin(), flyer.end(),
            [](const FlyerNode& a, const FlyerNode& b) { return a.dof < b.dof; });

  flyer_face_area_ = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned() || cell->material_id() != flyer_body) continue;
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary()) {
        const auto n = outward_normal(cell, f);
        if (n[2] > 0.99 * n.norm()) flyer_face_area_ += cell->face(f)->measure();
      }
  }
  flyer_face_area_ = dealii::Utilities::MPI::sum(flyer_face_area_, comm);

  // The target's facing surface: boundary faces of the other bodies with outward normal -z,
  // bucketed by their bounding boxes in (x, y).
  const double tol = 1e-6 * h_min, bucket = h_min;
  std::vector<TargetFace> faces;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned() || cell->material_id() == flyer_body) continue;
    for (const unsigned int f : cell->face_indices()) {
      if (!cell->face(f)->at_boundary()) continue;
      const auto n = outward_normal(cell, f);
      if (n.norm() == 0 || n[2] / n.norm() > -0.99) continue;
      TargetFace t{cell, cell->face(f)->center()[2], 1e300, -1e300, 1e300, -1e300};
      for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v) {
        const auto& p = cell->face(f)->vertex(v);
        t.x0 = std::min(t.x0, p[0]), t.x1 = std::max(t.x1, p[0]);
        t.y0 = std::min(t.y0, p[1]), t.y1 = std::max(t.y1, p[1]);
      }
      faces.push_back(t);
    }
  }
  auto key = [&](double x, double y) {
    return std::make_pair(std::llround(std::floor(x / bucket)),
                          std::llround(std::floor(y / bucket)));
  };
  std::map<std::pair<long long, long long>, std::vector<std::size_t>> buckets;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto [i0, j0] = key(faces[i].x0 - tol, faces[i].y0 - tol);
    const auto [i1, j1] = key(faces[i].x1 + tol, faces[i].y1 + tol);
    for (long long ki = i0; ki <= i1; ++ki)
      for (long long kj = j0; kj <= j1; ++kj)
        buckets[{ki, kj}].push_back(i);
  }

  const auto& fe = dof_handler.get_fe();
  std::vector<dof_index> cell_dofs(fe.dofs_per_cell);
  std::vector<Candidate> local;
  for (const auto& f : flyer) {
    const auto it = buckets.find(key(f.x, f.y));
    if (it == buckets.end()) continue;
    const TargetFace* best = nullptr;
    dealii::Point<3> best_unit;
    for (const std::size_t i : it->second) {
      const TargetFace& t = faces[i];
      if (f.x < t.x0 - tol || f.x > t.x1 + tol || f.y < t.y0 - tol || f.y > t.y1 + tol) continue;
      if (t.z < f.z - tol || (best && t.z >= best->z)) continue; // the nearest face ahead
      dealii::Point<3> unit;
      try {
        unit = mapping.transform_real_to_unit_cell(t.cell, dealii::Point<3>(f.x, f.y, t.z));
      } catch (const typename dealii::Mapping<3>::ExcTransformationFailed&) {
        continue;
      }
      if (!dealii::GeometryInfo<3>::is_inside_unit_cell(unit, 1e-6)) continue;
      best = &t;
      best_unit = dealii::GeometryInfo<3>::project_to_unit_cell(unit);
    }
    if (!best) continue;
    Candidate c;
    c.flyer_dof = f.dof;
    c.gap0 = best->z - f.z;
    best->cell->get_dof_indices(cell_dofs);
    for (unsigned int i = 0; i < fe.dofs_per_cell; ++i) {
      if (fe.system_to_component_index(i).first != 2) continue;
      const double w = fe.shape_value_component(i, best_unit, 2);
      if (std::abs(w) < 1e-10) continue; // the DoFs off the face, and a vertex the point is not at
      c.dofs.push_back(cell_dofs[i]);
      c.weights.push_back(w);
      c.masses.push_back(ghosted_mass[cell_dofs[i]]);
    }
    local.push_back(std::move(c));
  }

  // The same constraint list on every rank: the first rank's candidate for each flyer node (a
  // node above an edge between two ranks' cells gets the same point from either).
  std::map<dof_index, Candidate> chosen;
  for (auto& part : dealii::Utilities::MPI::all_gather(comm, local))
    for (auto& c : part)
      chosen.emplace(c.flyer_dof, std::move(c));
  const auto& owned = dof_handler.locally_owned_dofs();
  std::map<dof_index, unsigned int> node_of;
  auto node = [&](dof_index dof, double m) {
    const auto [it, added] = node_of.emplace(dof, static_cast<unsigned int>(nodes_.size()));
    if (added) nodes_.push_back({dof, m, owned.is_element(dof)});
    return it->second;
  };
  reduced_mass_ = 0;
  max_target_nodes_ = 0;
  free_flyer_nodes_ = 0;
  for (const auto& f : flyer) {
    const auto it = chosen.find(f.dof);
    if (it == chosen.end()) {
      ++free_flyer_nodes_;
      continue;
    }
    const Candidate& c = it->second;
    Constraint k;
    k.flyer = node(f.dof, f.mass);
    k.gap0 = c.gap0;
    k.inverse_mass = 1 / f.mass;
    for (std::size_t j = 0; j < c.dofs.size(); ++j) {
      k.targets.push_back({node(c.dofs[j], c.masses[j]), c.weights[j]});
      k.inverse_mass += c.weights[j] * c.weights[j] / c.masses[j];
    }
    reduced_mass_ += 1 / k.inverse_mass;
    max_target_nodes_ = std::max(max_target_nodes_, k.targets.size());
    constraints_.push_back(std::move(k));
  }
  if (constraints_.empty())
    throw sb::InputError(fmt::format(
        "continuum contact: none of the flyer's {} front nodes (faces facing +z, the impact "
        "direction) has a target face in front of it",
        flyer.size()));
  gap_tolerance_ = 1e-12 * h_min;
  buffer_.resize(3 * nodes_.size());
  velocity_.resize(nodes_.size());
  force_.resize(nodes_.size());
  lambda_.resize(constraints_.size());
}

double SurfaceContact::flyer_force() const {
  double sum = 0;
  for (const double l : lambda_)
    sum += l;
  return sum;
}

SurfaceContact::Work SurfaceContact::add_forces(const Vector& u, const Vector& v, Vector& r,
                                                double dt, double h) const {
  // (u, v, r) of every node a constraint touches, from their owners.
  std::fill(buffer_.begin(), buffer_.end(), 0.0);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].owned) {
      buffer_[3 * i] = u[nodes_[i].dof];
      buffer_[3 * i + 1] = v[nodes_[i].dof];
      buffer_[3 * i + 2] = r[nodes_[i].dof];
    }
  if (dealii::Utilities::MPI::n_mpi_processes(comm_) > 1)
    dealii::Utilities::MPI::sum(buffer_, comm_, buffer_);
  // v* = v_{n-1/2} + h r / m: the velocities at n+1/2 without contact, updated as lambdas change.
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    velocity_[i] = buffer_[3 * i + 1] + h * buffer_[3 * i + 2] / nodes_[i].mass;
  std::fill(force_.begin(), force_.end(), 0.0);
  std::fill(lambda_.begin(), lambda_.end(), 0.0);

  // Projected Gauss-Seidel on the predicted gaps, lambda >= 0 (the same order on every rank).
  constexpr int kMaxSweeps = 200;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double worst = 0;
    for (std::size_t c = 0; c < constraints_.size(); ++c) {
      const Constraint& k = constraints_[c];
      double gap = k.gap0 - buffer_[3 * k.flyer], rate = -velocity_[k.flyer];
      for (const Target& t : k.targets) {
        gap += t.weight * buffer_[3 * t.node];
        rate += t.weight * velocity_[t.node];
      }
      const double predicted = gap + dt * rate;
      const double next = std::max(0.0, lambda_[c] - predicted / (dt * h * k.inverse_mass));
      const double d = next - lambda_[c];
      if (lambda_[c] > 0 || predicted < 0) worst = std::max(worst, std::abs(predicted));
      if (d == 0) continue;
      lambda_[c] = next;
      force_[k.flyer] -= d;
      velocity_[k.flyer] -= h * d / nodes_[k.flyer].mass;
      for (const Target& t : k.targets) {
        force_[t.node] += t.weight * d;
        velocity_[t.node] += h * t.weight * d / nodes_[t.node].mass;
      }
    }
    if (worst <= gap_tolerance_) break;
  }

  Work work;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (force_[i] == 0) continue;
    if (nodes_[i].owned) r[nodes_[i].dof] += force_[i];
    work.before += 0.5 * dt * force_[i] * buffer_[3 * i + 1];
    work.after += 0.5 * dt * force_[i] * velocity_[i];
  }
  for (const double l : lambda_)
    work.closed += l > 0;
  return work;
}

} // namespace sb::continuum
