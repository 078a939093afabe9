#include "lattice/rollers.hpp"

#include "workbench/base/error.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {

void RollerConstraints::project(double* f) const {
  for (std::size_t r = 0; r < particle.size(); ++r) {
    double* v = f + 3 * particle[r];
    for (int c = 0; c < count[r]; ++c) {
      const double* d = &direction[9 * r + 3 * c];
      const double dot = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
      v[0] -= dot * d[0];
      v[1] -= dot * d[1];
      v[2] -= dot * d[2];
    }
  }
}

void RollerConstraints::project_drift(double* v, double* u, double dt) const {
  for (std::size_t r = 0; r < particle.size(); ++r) {
    double* vp = v + 3 * particle[r];
    double* up = u + 3 * particle[r];
    for (int c = 0; c < count[r]; ++c) {
      const double* d = &direction[9 * r + 3 * c];
      const double dot = vp[0] * d[0] + vp[1] * d[1] + vp[2] * d[2];
      for (int a = 0; a < 3; ++a) {
        vp[a] -= dot * d[a];
        up[a] -= dt * dot * d[a];
      }
    }
  }
}

RollerConstraints build_rollers(const Mesh& mesh, const Lattice& L,
                                const std::vector<std::string>& surfaces) {
  RollerConstraints rc;
  if (surfaces.empty()) return rc;
  std::vector<int> particle_of(mesh.nodes.size(), -1);
  for (std::size_t p = 0; p < L.particle_count(); ++p)
    particle_of[L.particles.mesh_node[p]] = static_cast<int>(p);
  std::vector<int> wanted(mesh.surfaces.size(), 0);
  for (const auto& name : surfaces) {
    const int s = mesh.surface_index(name);
    if (s < 0)
      throw InputError(fmt::format("boundary.rollers: the geometry has no surface '{}'", name));
    wanted[s] = 1;
  }
  const int npf = mesh.nodes_per_face();
  // Per particle, the face-normal groups seen so far: summed normals (sign-aligned).
  std::vector<std::vector<std::array<double, 3>>> groups(L.particle_count());
  for (std::size_t f = 0; f < mesh.face_surface.size(); ++f) {
    if (!wanted[mesh.face_surface[f]]) continue;
    const Vec3& a = mesh.nodes[mesh.faces[npf * f]];
    const Vec3& b = mesh.nodes[mesh.faces[npf * f + 1]];
    const Vec3& c = mesh.nodes[mesh.faces[npf * f + 2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    std::array<double, 3> n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                               e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0)) continue;
    for (double& x : n)
      x /= len;
    for (int k = 0; k < npf; ++k) {
      const int p = particle_of[mesh.faces[npf * f + k]];
      if (p < 0) continue;
      bool merged = false;
      for (auto& g : groups[p]) {
        const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        const double dot = (g[0] * n[0] + g[1] * n[1] + g[2] * n[2]) / gl;
        if (std::abs(dot) > std::cos(10.0 * M_PI / 180.0)) {
          const double s = dot > 0 ? 1.0 : -1.0;
          for (int a2 = 0; a2 < 3; ++a2)
            g[a2] += s * n[a2];
          merged = true;
          break;
        }
      }
      if (!merged) groups[p].push_back(n);
    }
  }
  for (std::size_t p = 0; p < groups.size(); ++p) {
    if (groups[p].empty()) continue;
    // Gram-Schmidt over the group normals; at most three independent directions.
    double dirs[9];
    int count = 0;
    for (const auto& g : groups[p]) {
      double v[3] = {g[0], g[1], g[2]};
      for (int c = 0; c < count; ++c) {
        const double dot = v[0] * dirs[3 * c] + v[1] * dirs[3 * c + 1] + v[2] * dirs[3 * c + 2];
        for (int a = 0; a < 3; ++a)
          v[a] -= dot * dirs[3 * c + a];
      }
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (len < 1e-3 || count == 3) continue;
      for (int a = 0; a < 3; ++a)
        dirs[3 * count + a] = v[a] / len;
      ++count;
    }
    rc.particle.push_back(static_cast<int>(p));
    rc.count.push_back(count);
    for (int k = 0; k < 9; ++k)
      rc.direction.push_back(k < 3 * count ? dirs[k] : 0.0);
  }
  return rc;
}

} // namespace sb::lattice
