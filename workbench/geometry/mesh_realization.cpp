#include "workbench/geometry/mesh_realization.hpp"

#include "workbench/base/error.hpp"
#include "workbench/base/vec3.hpp"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <unordered_map>
#include <vector>

namespace sb {
namespace {

Vec3 unit(const Vec3& a) {
  const double l = norm(a);
  return {a[0] / l, a[1] / l, a[2] / l};
}

/// Uniform double in [-1, 1) from the generator's top 53 bits (the same on every platform, which
/// std::uniform_real_distribution does not promise).
double symmetric_unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0;
}

constexpr int kTriangle = 2; // gmsh element type

/// The triangles of one surface with the positions of their nodes, and per interior node the
/// triangles around it and its shortest edge.
struct SurfacePatch {
  std::vector<std::size_t> node_tag;          // every node of the triangles
  std::vector<Vec3> x;                        // their positions
  std::vector<std::array<int, 3>> triangle;   // local node indices
  std::vector<Vec3> normal0;                  // (b - a) x (c - a) as meshed
  std::vector<std::vector<int>> around;       // triangles per local node
  std::vector<double> shortest;               // shortest edge per local node
  std::unordered_map<std::size_t, int> local; // node tag -> local index
};

SurfacePatch read_patch(int tag) {
  SurfacePatch p;
  std::vector<std::size_t> tags;
  std::vector<double> xyz, uv;
  gmsh::model::mesh::getNodes(tags, xyz, uv, 2, tag, /*includeBoundary=*/true, false);
  auto& local = p.local;
  for (std::size_t i = 0; i < tags.size(); ++i) {
    local[tags[i]] = static_cast<int>(i);
    p.node_tag.push_back(tags[i]);
    p.x.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  }
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, node_tags;
  gmsh::model::mesh::getElements(types, element_tags, node_tags, 2, tag);
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (types[t] != kTriangle) continue;
    for (std::size_t k = 0; k + 2 < node_tags[t].size(); k += 3)
      p.triangle.push_back({local.at(node_tags[t][k]), local.at(node_tags[t][k + 1]),
                            local.at(node_tags[t][k + 2])});
  }
  p.around.resize(p.x.size());
  p.shortest.assign(p.x.size(), std::numeric_limits<double>::max());
  for (std::size_t t = 0; t < p.triangle.size(); ++t) {
    const auto& v = p.triangle[t];
    p.normal0.push_back(cross(sub(p.x[v[1]], p.x[v[0]]), sub(p.x[v[2]], p.x[v[0]])));
    for (int a = 0; a < 3; ++a) {
      p.around[v[a]].push_back(static_cast<int>(t));
      const Vec3 e = sub(p.x[v[a]], p.x[v[(a + 1) % 3]]);
      const double len = std::sqrt(dot(e, e));
      p.shortest[v[a]] = std::min(p.shortest[v[a]], len);
      p.shortest[v[(a + 1) % 3]] = std::min(p.shortest[v[(a + 1) % 3]], len);
    }
  }
  return p;
}

/// Every triangle around local node i keeps its orientation and a quarter of its area.
bool triangles_ok(const SurfacePatch& p, int i) {
  for (int t : p.around[i]) {
    const auto& v = p.triangle[t];
    const Vec3 n = cross(sub(p.x[v[1]], p.x[v[0]]), sub(p.x[v[2]], p.x[v[0]]));
    if (!(dot(n, p.normal0[t]) >= 0.25 * dot(p.normal0[t], p.normal0[t]))) return false;
  }
  return true;
}

} // namespace

void perturb_surface_mesh(long r) {
  if (r == 0) return;
  if (r < 0) throw InputError("lattice.realization = " + std::to_string(r) + ": expected >= 0");
  // Seeded from r alone (times a fixed odd constant, so that nearby r give unrelated streams).
  std::mt19937_64 rng(static_cast<std::uint64_t>(r) * 0x9E3779B97F4A7C15ull);
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::sort(surfaces.begin(), surfaces.end());
  for (const auto& [dim, tag] : surfaces) {
    std::vector<std::size_t> inner;
    std::vector<double> xyz, uv;
    gmsh::model::mesh::getNodes(inner, xyz, uv, 2, tag, /*includeBoundary=*/false, true);
    if (inner.empty()) continue;
    SurfacePatch p = read_patch(tag);
    std::vector<std::size_t> order(inner.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return inner[a] < inner[b]; });
    for (std::size_t k : order) {
      const int i = p.local.at(inner[k]);
      double a, b;
      do {
        a = symmetric_unit(rng);
        b = symmetric_unit(rng);
      } while (a * a + b * b > 1);
      const std::vector<double> uv0 = {uv[2 * k], uv[2 * k + 1]};
      std::vector<double> jac;
      gmsh::model::getDerivative(2, tag, uv0, jac);
      const Vec3 xu{jac[0], jac[1], jac[2]}, xv{jac[3], jac[4], jac[5]};
      const Vec3 t1 = unit(xu), t2 = cross(unit(cross(xu, xv)), t1);
      // Parametric step of the tangent step delta: least squares J duv = delta.
      const double guu = dot(xu, xu), guv = dot(xu, xv), gvv = dot(xv, xv);
      const double det = guu * gvv - guv * guv;
      const Vec3 x0 = p.x[i];
      bool moved = false;
      for (double scale : {1.0, 0.5}) {
        const double len = scale * kRealizationAmplitude * p.shortest[i];
        const Vec3 delta{len * (a * t1[0] + b * t2[0]), len * (a * t1[1] + b * t2[1]),
                         len * (a * t1[2] + b * t2[2])};
        const double ru = dot(xu, delta), rv = dot(xv, delta);
        const std::vector<double> uv1 = {uv0[0] + (gvv * ru - guv * rv) / det,
                                         uv0[1] + (guu * rv - guv * ru) / det};
        std::vector<double> x1;
        gmsh::model::getValue(2, tag, uv1, x1);
        p.x[i] = {x1[0], x1[1], x1[2]};
        if (triangles_ok(p, i)) {
          gmsh::model::mesh::setNode(inner[k], x1, uv1);
          moved = true;
          break;
        }
      }
      if (!moved) p.x[i] = x0;
    }
  }
}

} // namespace sb
