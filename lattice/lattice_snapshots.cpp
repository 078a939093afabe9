#include "lattice/lattice_snapshots.hpp"

#include "workbench/output/vtk_output.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb::lattice {

SnapshotWriter::SnapshotWriter(const std::filesystem::path& out_dir) : dir_(out_dir) {}

void SnapshotWriter::write(const Solver& solver) {
  const Lattice& L = solver.lattice();
  const std::size_t n = L.particle_count();
  const auto& u = solver.displacement();
  std::vector<Vec3> points(n);
  VtkField disp{"displacement", 3, u};
  VtkField vel{"velocity", 3, solver.velocity()};
  VtkField body{"body", 1, std::vector<double>(n)};
  VtkField mass{"mass", 1, L.particles.mass};
  VtkField damage{"damage", 1, std::vector<double>(n, 0.0)};
  VtkField broken{"broken_bonds", 1, std::vector<double>(n, 0.0)};
  for (std::size_t p = 0; p < n; ++p) {
    for (int a = 0; a < 3; ++a)
      points[p][a] = L.particles.position[3 * p + a] + u[3 * p + a];
    body.values[p] = L.particles.body[p];
  }
  for (const auto& g : solver.groups())
    for (std::size_t b = g->begin(); b < g->end(); ++b) {
      const double D = g->damage(b);
      if (D <= 0) continue;
      for (int p : {L.bonds.i[b], L.bonds.j[b]}) {
        damage.values[p] = std::max(damage.values[p], D);
        if (D >= 1.0) broken.values[p] += 1.0;
      }
    }
  const std::string name = fmt::format("lattice_{:04d}.vtu", files_.size());
  std::filesystem::create_directories(dir_ / "fields");
  write_points_vtu(dir_ / "fields" / name, points, {disp, vel, body, damage, broken, mass});
  files_.emplace_back(solver.time(), "fields/" + name);
  write_pvd(dir_ / "lattice.pvd", files_);
}

} // namespace sb::lattice
