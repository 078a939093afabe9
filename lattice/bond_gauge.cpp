#include "lattice/bond_gauge.hpp"

#include "lattice/vec4.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {

BondGauges::BondGauges(const Lattice& L, const std::vector<GaugeDefinition>& gauges, double slab,
                       GaugeKind kind, const std::vector<double>& bond_weight, GaugeForce force) {
  if (kind == GaugeKind::plane) slab = 0;
  // H_i mixes the weights of every bond at i, so no bond's weight divides a pair force out.
  if (force == GaugeForce::pair && !bond_weight.empty())
    throw InputError("lattice.gauge_force = \"pair\" cannot read a lattice whose bonds carry a "
                     "coupling's energy weights; expected \"spring\"");
  if (kind == GaugeKind::virial && !(slab > 0))
    throw InputError("lattice.gauge = \"virial\" needs a slab of positive thickness");
  const auto& X = L.particles.position;
  row_.push_back(0);
  for (const auto& g : gauges) {
    if (!(g.radius > 0))
      throw InputError(fmt::format("gauge '{}': radius must be > 0 (got {} m)", g.name, g.radius));
    double n[3] = {g.normal[0], g.normal[1], g.normal[2]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& v : n)
      v /= len;
    names_.push_back(g.name);
    normal_.insert(normal_.end(), n, n + 3);
    area_.push_back(M_PI * g.radius * g.radius);
    // virial: the particles within slab / 2 of the plane and the gauge radius of its axis.
    std::vector<unsigned char> in_cylinder;
    double cylinder_volume = 0;
    if (kind == GaugeKind::virial) {
      in_cylinder.assign(L.particle_count(), 0);
      for (std::size_t p = 0; p < L.particle_count(); ++p) {
        double z = 0, q2 = 0;
        for (int a = 0; a < 3; ++a)
          z += (X[3 * p + a] - g.center[a]) * n[a];
        for (int a = 0; a < 3; ++a) {
          const double r = X[3 * p + a] - g.center[a] - z * n[a];
          q2 += r * r;
        }
        in_cylinder[p] = std::abs(z) <= 0.5 * slab && q2 <= g.radius * g.radius;
        if (in_cylinder[p]) cylinder_volume += L.particles.volume[p];
      }
    }
    for (std::size_t b = 0; b < L.bond_count(); ++b) {
      const int i = L.bonds.i[b], j = L.bonds.j[b];
      double zi = 0, zj = 0, mid[3];
      for (int a = 0; a < 3; ++a) {
        zi += (X[3 * i + a] - g.center[a]) * n[a];
        zj += (X[3 * j + a] - g.center[a]) * n[a];
        mid[a] = 0.5 * (X[3 * i + a] + X[3 * j + a]) - g.center[a];
      }
      const double zm = mid[0] * n[0] + mid[1] * n[1] + mid[2] * n[2];
      double r2 = 0;
      for (int a = 0; a < 3; ++a)
        r2 += (mid[a] - zm * n[a]) * (mid[a] - zm * n[a]);
      const double lo = std::min(zi, zj), hi = std::max(zi, zj);
      double fraction;
      if (kind == GaugeKind::virial) { // half a bond per end inside the cylinder
        fraction = 0.5 * (in_cylinder[i] + in_cylinder[j]) * (hi - lo) / slab;
      } else if (r2 > g.radius * g.radius) {
        continue;
      } else if (slab > 0)
        fraction = std::max(0.0, std::min(hi, 0.5 * slab) - std::max(lo, -0.5 * slab)) / slab;
      else
        fraction = (lo <= 0 && hi > 0) ? 1.0 : 0.0;
      if (fraction <= 0) continue;
      const auto nb = L.bonds.normal(b);
      const double dot = nb[0] * n[0] + nb[1] * n[1] + nb[2] * n[2];
      const double sign = dot > 0 ? 1.0 : (dot < 0 ? -1.0 : 0.0); // Eq. 9
      if (sign == 0) continue;
      const double w = bond_weight.empty() ? 1.0 : bond_weight[b];
      if (!(w > 0)) continue;
      bond_.push_back(static_cast<int>(b));
      if (force == GaugeForce::pair && !L.stencil.grad.empty()) { // i's row sorted by neighbour
        const auto& nbr = L.adjacency.neighbour;
        const auto first = nbr.begin() + L.adjacency.row[i],
                   last = nbr.begin() + L.adjacency.row[i + 1];
        entry_.push_back(static_cast<int>(std::lower_bound(first, last, j) - nbr.begin()));
      }
      weight_.push_back(sign * fraction / w);
    }
    if (kind == GaugeKind::virial) // V = the particles' own volumes, not A_g h
      area_.back() = cylinder_volume / slab;
    row_.push_back(bond_.size());
    if (row_.back() == row_[row_.size() - 2])
      throw InputError(fmt::format("gauge '{}': no bond of the lattice crosses its plane within "
                                   "radius {} m of ({}, {}, {}) m",
                                   g.name, g.radius, g.center[0], g.center[1], g.center[2]));
  }
}

void BondGauges::evaluate(const Lattice& L, const BondForces& f, std::vector<double>& out,
                          const double* H) const {
  out.resize(names_.size());
  const bool pair = force_read(H) == GaugeForce::pair;
  for (std::size_t g = 0; g < names_.size(); ++g) {
    const double* n = &normal_[3 * g];
    const v4d nv = load3(n);
    const auto n_dot_Hg = [nv](const double* t, const StencilScalar* v) { // n . (H v)
      v4d c0, c1, c2;
      sym_columns(t, c0, c1, c2);
      return dot3((c0 * splat(v[0]) + c1 * splat(v[1])) + c2 * splat(v[2]), nv);
    };
    double sum = 0;
    for (std::size_t q = row_[g]; q < row_[g + 1]; ++q) {
      const int b = bond_[q];
      const auto nb = L.bonds.normal(b);
      const double* fs = f.fs(b);
      double Fn = f.fn(b) * (nb[0] * n[0] + nb[1] * n[1] + nb[2] * n[2]);
      if (pair) { // n . (H_i g_ij - H_j g_ji), H stored as (xx yy zz yz xz xy)
        const int e = entry_[q];
        Fn += n_dot_Hg(H + 6 * L.bonds.i[b], &L.stencil.grad[3 * e]) -
              n_dot_Hg(H + 6 * L.bonds.j[b], &L.stencil.grad_reverse[3 * e]);
      } else
        Fn += fs[0] * n[0] + fs[1] * n[1] + fs[2] * n[2];
      sum += weight_[q] * Fn;
    }
    out[g] = -sum / area_[g];
  }
}

} // namespace sb::lattice
