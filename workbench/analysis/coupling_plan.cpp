#include "workbench/analysis/coupling_plan.hpp"

#include "workbench/geometry/geometry.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace sb {

CouplingPlan plan_coupling(const Scene& s, const Mesh& tets, const Mesh& hexes) {
  if (!s.coupling) throw std::logic_error("plan_coupling: the scene has no [coupling]");
  CouplingPlan p;
  p.interface_z = s.coupling->interface_z;
  p.overlap_end_z = s.coupling->overlap_end_z;
  p.all_particles = tets.nodes.size();
  for (const Vec3& x : tets.nodes) {
    if (x[2] <= p.overlap_end_z) ++p.lattice_particles;
    if (x[2] >= p.interface_z && x[2] <= p.overlap_end_z) ++p.overlap_particles;
  }
  p.all_cells = hexes.n_cells();
  const int npc = hexes.nodes_per_cell();
  p.continuum_cell_step = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < hexes.n_cells(); ++c) {
    double z = 0;
    for (int k = 0; k < npc; ++k)
      z += hexes.nodes[static_cast<std::size_t>(hexes.cells[c * npc + k])][2] / npc;
    if (z < p.interface_z) continue;
    ++p.continuum_cells;
    if (z <= p.overlap_end_z) ++p.overlap_cells;
    const Body& b = s.body(hexes.bodies[static_cast<std::size_t>(hexes.cell_body[c])].name);
    const double c_L = longitudinal_wave_speed(b.elastic, b.material.density);
    p.continuum_cell_step = std::min(p.continuum_cell_step, hex_cell_size(hexes, c) / c_L);
  }
  return p;
}

std::string describe_coupling_plan(const Scene& s, const CouplingPlan& p) {
  const auto& c = *s.coupling;
  const auto share = [](std::size_t part, std::size_t whole) {
    return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
  };
  std::string out = fmt::format(
      "  coupling ({}): lattice below z = {:.3f} mm, continuum above z = {:.3f} mm, overlap "
      "{:.3f} .. {:.3f} mm ({:g} x lattice.particle_size)\n",
      enum_name(c.method), p.overlap_end_z * 1e3, p.interface_z * 1e3, p.interface_z * 1e3,
      p.overlap_end_z * 1e3, c.overlap_per_particle_size);
  out +=
      fmt::format("    lattice region: {} of {} particles ({:.1f} %), {} in the overlap; "
                  "continuum region: {} of {} cells ({:.1f} %), {} in the overlap\n",
                  p.lattice_particles, p.all_particles, share(p.lattice_particles, p.all_particles),
                  p.overlap_particles, p.continuum_cells, p.all_cells,
                  share(p.continuum_cells, p.all_cells), p.overlap_cells);
  out += fmt::format("    time step: one for both sides, the lattice's (above); the continuum's "
                     "cells alone would allow h / c_L = {:.4g} ns (the smallest over its cells, h "
                     "= V / A_max, before cfl)\n",
                     p.continuum_cell_step * 1e9);
  out += "    the coupled run itself (--method coupled) is not built yet: `run` runs the whole "
         "scene with each method\n";
  return out;
}

} // namespace sb
