#include "workbench/analysis/coupling_plan.hpp"

#include "workbench/geometry/geometry.hpp"
#include "workbench/geometry/mesh_region.hpp"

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
  // The regions exactly as the coupled run cuts them (mesh_region.hpp).
  const Mesh lattice = cells_below(tets, p.overlap_end_z);
  p.lattice_particles = lattice.nodes.size();
  for (const Vec3& x : lattice.nodes)
    if (x[2] >= p.interface_z) ++p.overlap_particles;
  p.all_cells = hexes.n_cells();
  const Mesh continuum = cells_above(hexes, p.interface_z);
  p.continuum_cells = continuum.n_cells();
  const int npc = continuum.nodes_per_cell();
  p.continuum_cell_step = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < continuum.n_cells(); ++c) {
    double z = 0;
    for (int k = 0; k < npc; ++k)
      z += continuum.nodes[static_cast<std::size_t>(continuum.cells[c * npc + k])][2] / npc;
    if (z <= p.overlap_end_z) ++p.overlap_cells;
    const Body& b = s.body(continuum.bodies[static_cast<std::size_t>(continuum.cell_body[c])].name);
    const double c_L = longitudinal_wave_speed(b.elastic, b.material.density);
    p.continuum_cell_step = std::min(p.continuum_cell_step, hex_cell_size(continuum, c) / c_L);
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
  out += fmt::format("    time step: one for both sides, the smaller of the lattice's in contact "
                     "(above) and the continuum's; the continuum's cells alone would allow h / c_L "
                     "= {:.4g} ns (the smallest over its cells, h = V / A_max, before cfl)\n",
                     p.continuum_cell_step * 1e9);
  out += "    run it: shockbench run CASE --method coupled (compare runs it beside the others)\n";
  return out;
}

} // namespace sb
