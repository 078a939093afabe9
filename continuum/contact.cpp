#include "continuum/contact.hpp"

#include "workbench/error.hpp"

#include <deal.II/base/mpi.templates.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>

namespace sb::continuum {

namespace {

struct FaceNode {
  double x = 0, y = 0, z = 0, mass = 0;
  dealii::types::global_dof_index dof = 0; // z component
  bool flyer = false;
  template <class Archive> void serialize(Archive& ar, const unsigned int) {
    ar& x& y& z& mass& dof& flyer;
  }
};

/// The owned nodes on boundary faces whose outward normal is +z (flyer) or -z (others).
std::vector<FaceNode> impact_face_nodes(const NodeTable& table, const dealii::Mapping<3>& mapping,
                                        const dealii::DoFHandler<3>& dof_handler,
                                        unsigned int flyer_body,
                                        const NodePairContact::Vector& mass) {
  std::set<long> seen;
  std::vector<FaceNode> out;
  const auto& owned = dof_handler.locally_owned_dofs();
  table.for_each_boundary_dof(
      mapping, dof_handler, 2,
      [&](const NodeTable::Cell& cell, unsigned int, const NodeTable::Normal& normal) {
        return cell->material_id() == flyer_body ? normal[2] > 0.99 : normal[2] < -0.99;
      },
      [&](long n, dealii::types::global_dof_index dof, const NodeTable::Normal&,
          const NodeTable::Cell& cell) {
        if (!owned.is_element(dof)) return;
        if (n < 0 || !seen.insert(n).second) return;
        const auto& p = table.nodes()[n].position;
        out.push_back({p[0], p[1], p[2], mass[dof], dof, cell->material_id() == flyer_body});
      });
  return out;
}

} // namespace

void NodePairContact::build(const NodeTable& table, const dealii::Mapping<3>& mapping,
                            const dealii::DoFHandler<3>& dof_handler, unsigned int flyer_body,
                            const Vector& mass, double h_min, MPI_Comm comm) {
  comm_ = comm;
  pairs_.clear();
  // Every rank gets every impact-face node, so every rank holds the same pair list.
  const auto local = impact_face_nodes(table, mapping, dof_handler, flyer_body, mass);
  std::vector<FaceNode> all;
  for (const auto& part : dealii::Utilities::MPI::all_gather(comm, local))
    all.insert(all.end(), part.begin(), part.end());
  std::sort(all.begin(), all.end(),
            [](const FaceNode& a, const FaceNode& b) { return a.dof < b.dof; });

  // Facing nodes of the two separately meshed faces coincide up to gmsh's round-off, which
  // grows with the mesh's extent, not its size: a tolerance of 1e-3 of the smallest cell pairs
  // them at every mesh size and is far below any two distinct nodes' distance.
  const double tol = 1e-3 * h_min, bucket = 0.5 * h_min;
  auto key = [&](double x, double y) {
    return std::make_pair(std::llround(std::floor(x / bucket)),
                          std::llround(std::floor(y / bucket)));
  };
  std::map<std::pair<long long, long long>, std::vector<const FaceNode*>> targets;
  for (const auto& n : all)
    if (!n.flyer) targets[key(n.x, n.y)].push_back(&n);

  const auto& owned = dof_handler.locally_owned_dofs();
  reduced_mass_ = 0;
  for (const auto& f : all) {
    if (!f.flyer) continue;
    const FaceNode* best = nullptr;
    double nearest_xy = std::numeric_limits<double>::infinity();
    const auto [kx, ky] = key(f.x, f.y);
    for (long long i = kx - 1; i <= kx + 1; ++i)
      for (long long j = ky - 1; j <= ky + 1; ++j) {
        auto it = targets.find({i, j});
        if (it == targets.end()) continue;
        for (const FaceNode* t : it->second) {
          const double dxy = std::hypot(t->x - f.x, t->y - f.y);
          nearest_xy = std::min(nearest_xy, dxy);
          if (dxy <= tol && t->z > f.z - tol && (!best || t->z < best->z)) best = t;
        }
      }
    if (!best)
      throw sb::InputError(fmt::format(
          "continuum contact: flyer front node at ({:.6g}, {:.6g}, {:.6g}) m has no target node "
          "at the same x, y (nearest facing node {:.3g} m away in x, y); the node-pair contact "
          "needs the flyer and the target meshed with matching nodes on the impact faces (equal "
          "diameters, the same 2D mesh extruded)",
          f.x, f.y, f.z, nearest_xy));
    Pair p;
    p.flyer_dof = f.dof;
    p.target_dof = best->dof;
    p.gap0 = best->z - f.z;
    p.flyer_mass = f.mass;
    p.target_mass = best->mass;
    reduced_mass_ += f.mass * best->mass / (f.mass + best->mass);
    p.flyer_owned = owned.is_element(p.flyer_dof);
    p.target_owned = owned.is_element(p.target_dof);
    pairs_.push_back(p);
  }
  if (pairs_.empty())
    throw sb::InputError("continuum contact: the flyer has no front face facing +z (impact "
                         "direction) with a target face in front of it");
  buffer_.resize(6 * pairs_.size());
}

NodePairContact::Work NodePairContact::add_forces(const Vector& u, const Vector& v, Vector& r,
                                                  double dt, double h) const {
  // (u, v, r) of both nodes of every pair, from their owners.
  std::fill(buffer_.begin(), buffer_.end(), 0.0);
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const auto& p = pairs_[i];
    double* b = &buffer_[6 * i];
    if (p.flyer_owned) {
      b[0] = u[p.flyer_dof];
      b[1] = v[p.flyer_dof];
      b[2] = r[p.flyer_dof];
    }
    if (p.target_owned) {
      b[3] = u[p.target_dof];
      b[4] = v[p.target_dof];
      b[5] = r[p.target_dof];
    }
  }
  if (dealii::Utilities::MPI::n_mpi_processes(comm_) > 1)
    dealii::Utilities::MPI::sum(buffer_, comm_, buffer_);
  Work work;
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const auto& p = pairs_[i];
    const double* b = &buffer_[6 * i];
    const double gap = p.gap0 + b[3] - b[0];
    const double v_rel = b[4] - b[1]; // > 0: opening
    const double v_rel_free = (b[4] + h * b[5] / p.target_mass) - (b[1] + h * b[2] / p.flyer_mass);
    const double predicted = gap + dt * v_rel_free;
    if (predicted >= 0) continue;
    const double mu = p.flyer_mass * p.target_mass / (p.flyer_mass + p.target_mass);
    const double f = -predicted * mu / (dt * h); // > 0 pushes the target forward, the flyer back
    if (p.flyer_owned) r[p.flyer_dof] -= f;
    if (p.target_owned) r[p.target_dof] += f;
    // With the force the gap is zero at t_{n+1}: v_rel at n+1/2 is -gap / dt.
    ++work.closed;
    work.before += 0.5 * dt * f * v_rel;
    work.after += 0.5 * dt * f * (-gap / dt);
  }
  return work;
}

} // namespace sb::continuum
