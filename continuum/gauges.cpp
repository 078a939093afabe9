#include "continuum/gauges.hpp"

#include "workbench/base/error.hpp"

#include <deal.II/base/mpi.templates.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <tuple>

namespace sb::continuum {

namespace {

using CellKey = dealii::CellId::binary_type;
constexpr unsigned int record_size = 11; // gauge, left (4), right (4), flags, area

/// n.sigma.n for sigma stored as (xx, yy, zz, xy, xz, yz).
double normal_stress(const double* s, const dealii::Tensor<1, 3>& n) {
  return s[0] * n[0] * n[0] + s[1] * n[1] * n[1] + s[2] * n[2] * n[2] +
         2.0 * (s[3] * n[0] * n[1] + s[4] * n[0] * n[2] + s[5] * n[1] * n[2]);
}

void push_key(std::vector<double>& out, const CellKey& k) {
  for (unsigned int v : k)
    out.push_back(double(v));
}

CellKey read_key(const double* p) {
  CellKey k;
  for (int i = 0; i < 4; ++i)
    k[i] = static_cast<unsigned int>(p[i]);
  return k;
}

} // namespace

void GaugeSet::build(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
                     const std::vector<sb::GaugeSpec>& specs,
                     const std::function<double(unsigned int)>& impedance, MPI_Comm comm) {
  comm_ = comm;
  faces_.clear();
  owned_.clear();
  normals_.clear();
  areas_.clear();
  const auto& fe = dof_handler.get_fe();
  dealii::FEFaceValues<3> fv(mapping, fe, dealii::QGauss<2>(4),
                             dealii::update_quadrature_points | dealii::update_JxW_values |
                                 dealii::update_normal_vectors);

  // This rank's faces: each interior face once (by the owner of the cell behind it), as
  // (gauge, left key, right key, which sides exist, area inside the disk).
  std::vector<double> local;
  for (unsigned int g = 0; g < specs.size(); ++g) {
    const auto& pl = specs[g].plane;
    const dealii::Point<3> c(pl.center[0], pl.center[1], pl.center[2]);
    dealii::Tensor<1, 3> n;
    for (int d = 0; d < 3; ++d)
      n[d] = pl.normal[d];
    if (!(n.norm() > 0))
      throw sb::InputError(fmt::format("gauge '{}': surface '{}' has no plane (normal is zero)",
                                       specs[g].name, specs[g].surface));
    n /= n.norm();
    normals_.push_back(n);
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      const double h = cell->minimum_vertex_distance();
      for (const unsigned int f : cell->face_indices()) {
        if (std::abs((cell->face(f)->center() - c) * n) > 1e-6 * h) continue;
        fv.reinit(cell, f);
        const double along = fv.normal_vector(0) * n;
        if (std::abs(along) < 1.0 - 1e-6) continue;
        const bool behind = along > 0; // n points out of this cell: it is the left cell
        if (!cell->at_boundary(f) && !behind) continue; // the left cell's owner records it
        double inside = 0;
        for (unsigned int q = 0; q < fv.n_quadrature_points; ++q) {
          const dealii::Tensor<1, 3> r = fv.quadrature_point(q) - c;
          if ((r - (r * n) * n).norm() <= specs[g].radius) inside += fv.JxW(q);
        }
        if (inside <= 0) continue;
        const CellKey self = cell->id().to_binary<3>();
        const CellKey other =
            cell->at_boundary(f) ? CellKey{} : cell->neighbor(f)->id().to_binary<3>();
        local.push_back(g);
        push_key(local, behind ? self : other);
        push_key(local, behind ? other : self);
        // flags: 1 = left exists, 2 = right exists
        local.push_back(cell->at_boundary(f) ? (behind ? 1 : 2) : 3);
        local.push_back(inside);
      }
    }
  }

  // Every rank gets every face; the cells they touch, sorted, are the global gauge-cell list.
  std::vector<double> all;
  for (const auto& part : dealii::Utilities::MPI::all_gather(comm, local))
    all.insert(all.end(), part.begin(), part.end());
  std::vector<CellKey> keys;
  for (std::size_t r = 0; r < all.size(); r += record_size) {
    const int flags = static_cast<int>(all[r + 9]);
    if (flags & 1) keys.push_back(read_key(&all[r + 1]));
    if (flags & 2) keys.push_back(read_key(&all[r + 5]));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  auto index_of = [&](const CellKey& k) {
    return static_cast<int>(std::lower_bound(keys.begin(), keys.end(), k) - keys.begin());
  };
  areas_.assign(specs.size(), 0.0);
  for (std::size_t r = 0; r < all.size(); r += record_size) {
    Face face;
    face.gauge = static_cast<unsigned int>(all[r]);
    const int flags = static_cast<int>(all[r + 9]);
    face.left = (flags & 1) ? index_of(read_key(&all[r + 1])) : -1;
    face.right = (flags & 2) ? index_of(read_key(&all[r + 5])) : -1;
    face.area = all[r + 10];
    areas_[face.gauge] += face.area;
    faces_.push_back(face);
  }
  std::sort(faces_.begin(), faces_.end(), [](const Face& a, const Face& b) {
    return std::tie(a.gauge, a.left, a.right) < std::tie(b.gauge, b.left, b.right);
  });
  for (unsigned int g = 0; g < specs.size(); ++g)
    if (!(areas_[g] > 0)) {
      const auto& p = specs[g].plane.center;
      throw sb::InputError(fmt::format(
          "gauge '{}': no cell face of the continuum mesh lies on the plane of surface '{}' "
          "(centre ({:.6g}, {:.6g}, {:.6g}) m) within radius {:.6g} m",
          specs[g].name, specs[g].surface, p[0], p[1], p[2], specs[g].radius));
    }

  // The gauge cells this rank owns: impedance and the stencil of their mean velocity.
  impedance_.assign(keys.size(), 0.0);
  const dealii::QGauss<3> quadrature(fe.degree + 1);
  dealii::FEValues<3> cv(mapping, fe, quadrature,
                         dealii::update_values | dealii::update_JxW_values);
  std::vector<dealii::types::global_dof_index> dofs(fe.dofs_per_cell);
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const CellKey key = cell->id().to_binary<3>();
    if (!std::binary_search(keys.begin(), keys.end(), key)) continue;
    OwnedCell oc;
    oc.global = static_cast<unsigned int>(index_of(key));
    oc.active_cell = cell->active_cell_index();
    impedance_[oc.global] = impedance(cell->material_id());
    cv.reinit(cell);
    cell->get_dof_indices(dofs);
    const double volume = cell->measure();
    for (unsigned int i = 0; i < fe.dofs_per_cell; ++i) {
      const unsigned int comp = fe.system_to_component_index(i).first;
      double w = 0;
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        w += cv.shape_value_component(i, q, comp) * cv.JxW(q);
      std::array<double, 3> weight{0, 0, 0};
      weight[comp] = w / volume;
      oc.stencil.emplace_back(dofs[i], weight);
    }
    owned_.push_back(std::move(oc));
  }
  if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
    dealii::Utilities::MPI::sum(impedance_, comm, impedance_);
  buffer_.assign(9 * keys.size(), 0.0);
}

std::vector<double> GaugeSet::read(const std::vector<std::array<double, 6>>& cell_stress,
                                   const std::vector<int>& slot, const Vector& v_before,
                                   const Vector& v_after) const {
  std::fill(buffer_.begin(), buffer_.end(), 0.0);
  v_before.update_ghost_values();
  v_after.update_ghost_values();
  for (const auto& oc : owned_) {
    double* b = &buffer_[9 * oc.global];
    const auto& s = cell_stress[slot[oc.active_cell]];
    for (int k = 0; k < 6; ++k)
      b[k] = s[k];
    for (const auto& [dof, w] : oc.stencil) {
      const double v = 0.5 * (v_before(dof) + v_after(dof));
      for (int d = 0; d < 3; ++d)
        b[6 + d] += w[d] * v;
    }
  }
  v_before.zero_out_ghost_values();
  v_after.zero_out_ghost_values();
  if (dealii::Utilities::MPI::n_mpi_processes(comm_) > 1)
    dealii::Utilities::MPI::sum(buffer_, comm_, buffer_);

  std::vector<double> values(areas_.size(), 0.0);
  for (const auto& f : faces_) {
    const auto& n = normals_[f.gauge];
    auto state = [&](int cell, double& p, double& u) {
      const double* b = &buffer_[9 * cell];
      p = -normal_stress(b, n);
      u = b[6] * n[0] + b[7] * n[1] + b[8] * n[2];
    };
    double p = 0;
    if (f.left >= 0 && f.right >= 0) {
      double pl, ul, pr, ur;
      state(f.left, pl, ul);
      state(f.right, pr, ur);
      const double zl = impedance_[f.left], zr = impedance_[f.right];
      p = (zr * pl + zl * pr + zl * zr * (ul - ur)) / (zl + zr);
    } else {
      double u;
      state(f.left >= 0 ? f.left : f.right, p, u);
    }
    values[f.gauge] += f.area * p;
  }
  for (std::size_t g = 0; g < values.size(); ++g)
    values[g] /= areas_[g];
  return values;
}

} // namespace sb::continuum
