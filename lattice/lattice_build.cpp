#include "lattice/lattice_build.hpp"

#include "lattice/lattice_topology.hpp"
#include "lattice/morton_order.hpp"
#include "lattice/spring_stiffness.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {

namespace {

struct EdgeEntry {
  int a, b; // particles, a < b
  int tet;  // the tet that holds this edge (its body and volume are looked up: 12 bytes, not 24)
};

// Sorts v by (first(x), then `less` within equal first), first(x) in [0, n): a counting sort by
// the first key (linear), then a stable sort of each bucket (a few dozen entries). Several
// million entries in ~a tenth of the time std::sort takes; the order of entries that compare
// equal is the input order.
template <class T, class First, class Less>
void sort_by_first(std::vector<T>& v, std::size_t n, First first, Less less) {
  std::vector<std::size_t> start(n + 1, 0);
  for (const T& x : v)
    ++start[first(x) + 1];
  for (std::size_t k = 0; k < n; ++k)
    start[k + 1] += start[k];
  std::vector<T> out(v.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (const T& x : v)
    out[next[first(x)]++] = x;
  for (std::size_t k = 0; k < n; ++k)
    std::stable_sort(out.begin() + start[k], out.begin() + start[k + 1], less);
  v = std::move(out);
}

} // namespace

Lattice build_lattice(const Mesh& mesh, const std::vector<BodyElastic>& bodies, AlphaMode alpha,
                      BuildReport* report) {
  if (mesh.kind != MeshKind::tetrahedral)
    throw InputError("lattice: the lattice is built from a tetrahedral mesh (got hexahedra)");
  if (bodies.size() != mesh.bodies.size())
    throw InputError(fmt::format("lattice: {} bodies in the mesh but {} materials given",
                                 mesh.bodies.size(), bodies.size()));
  const std::size_t ntet = mesh.n_cells();
  const int nbody = static_cast<int>(bodies.size());
  Lattice L;
  for (const auto& b : bodies)
    L.body_names.push_back(b.name);
  BuildReport rep;
  rep.mesh_nodes = mesh.nodes.size();
  rep.tets = ntet;

  // Particles: the nodes used by tets, in mesh order for now.
  std::vector<int> particle_of(mesh.nodes.size(), -1);
  auto& P = L.particles;
  for (std::size_t c = 0; c < ntet; ++c)
    for (int k = 0; k < 4; ++k) {
      const int node = mesh.cells[4 * c + k];
      if (particle_of[node] < 0) {
        particle_of[node] = static_cast<int>(P.mesh_node.size());
        P.mesh_node.push_back(node);
      }
    }
  const std::size_t n = P.mesh_node.size();
  P.position.resize(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a)
      P.position[3 * p + a] = mesh.nodes[P.mesh_node[p]][a];
  P.mass.assign(n, 0.0);
  P.volume.assign(n, 0.0);
  std::vector<double> body_share(n * nbody, 0.0); // nodal volume per body
  rep.body_volume.assign(nbody, 0.0);

  std::vector<double> tet_volume_of(ntet); // |volume| of each tet, for the edges' shares
  std::vector<EdgeEntry> edges;
  edges.reserve(6 * ntet);
  std::vector<std::array<int, 4>> tet_faces; // sorted face vertices + the opposite vertex
  tet_faces.reserve(4 * ntet);
  for (std::size_t c = 0; c < ntet; ++c) {
    const int body = mesh.cell_body[c];
    if (body < 0 || body >= nbody)
      throw InputError(fmt::format("lattice: cell {} has body index {} (of {})", c, body, nbody));
    int v[4];
    for (int k = 0; k < 4; ++k)
      v[k] = particle_of[mesh.cells[4 * c + k]];
    double vol = tet_volume(mesh.nodes[mesh.cells[4 * c]], mesh.nodes[mesh.cells[4 * c + 1]],
                            mesh.nodes[mesh.cells[4 * c + 2]], mesh.nodes[mesh.cells[4 * c + 3]]);
    if (vol < 0) ++rep.inverted_tets;
    vol = std::abs(vol);
    tet_volume_of[c] = vol;
    if (!(vol > 0))
      throw InputError(fmt::format("lattice: tetrahedron {} of body '{}' has zero volume", c,
                                   bodies[body].name));
    rep.body_volume[body] += vol;
    for (int k = 0; k < 4; ++k) {
      P.volume[v[k]] += vol / 4.0;
      P.mass[v[k]] += bodies[body].density * vol / 4.0;
      body_share[static_cast<std::size_t>(v[k]) * nbody + body] += vol / 4.0;
    }
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        edges.push_back({std::min(v[a], v[b]), std::max(v[a], v[b]), static_cast<int>(c)});
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 4> f;
      int m = 0;
      for (int k = 0; k < 4; ++k)
        if (k != skip) f[m++] = v[k];
      std::sort(f.begin(), f.begin() + 3);
      f[3] = v[skip];
      tet_faces.push_back(f);
    }
  }
  P.body.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    int best = 0;
    for (int b = 1; b < nbody; ++b)
      if (body_share[p * nbody + b] > body_share[p * nbody + best]) best = b;
    P.body[p] = best;
  }

  // Boundary faces (held by one tet), normal pointing away from the tet's fourth vertex.
  sort_by_first(
      tet_faces, n, [](const std::array<int, 4>& f) { return f[0]; },
      [](const std::array<int, 4>& x, const std::array<int, 4>& y) { return x < y; });
  for (std::size_t q = 0; q < tet_faces.size(); ++q) {
    const auto& f = tet_faces[q];
    const auto same = [&](std::size_t r) {
      return r < tet_faces.size() && tet_faces[r][0] == f[0] && tet_faces[r][1] == f[1] &&
             tet_faces[r][2] == f[2];
    };
    if ((q > 0 && same(q - 1)) || same(q + 1)) continue; // interior face: held by two tets
    const double* x0 = &P.position[3 * f[0]];
    const double* x1 = &P.position[3 * f[1]];
    const double* x2 = &P.position[3 * f[2]];
    const double* xo = &P.position[3 * f[3]];
    const double e1[3] = {x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]};
    const double e2[3] = {x2[0] - x0[0], x2[1] - x0[1], x2[2] - x0[2]};
    double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                     e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    const double side =
        nrm[0] * (xo[0] - x0[0]) + nrm[1] * (xo[1] - x0[1]) + nrm[2] * (xo[2] - x0[2]);
    const double s = (side > 0 ? -1.0 : 1.0) / len;
    // Vertex order such that (b - a) x (c - a) points outward, like the normal.
    const int order[3] = {f[0], side > 0 ? f[2] : f[1], side > 0 ? f[1] : f[2]};
    L.boundary.vertex.insert(L.boundary.vertex.end(), order, order + 3);
    for (int a = 0; a < 3; ++a)
      L.boundary.normal.push_back(nrm[a] * s);
  }
  // The faces are done with: released before the edges' sort copies them (the build's peak
  // memory is that sort: 2 x 6 entries per tet).
  std::vector<std::array<int, 4>>().swap(tet_faces);

  // Unique edges with the volume each body contributes to them.
  sort_by_first(
      edges, n, [](const EdgeEntry& e) { return e.a; },
      [](const EdgeEntry& x, const EdgeEntry& y) { return x.b < y.b; });
  Bonds& B = L.bonds;
  std::vector<double> edge_share; // nbody per bond
  std::vector<double> share(nbody);
  B.i.reserve(edges.size() / 4); // ~7 tets share an edge: a generous start
  for (std::size_t e = 0; e < edges.size();) {
    std::size_t f = e;
    std::fill(share.begin(), share.end(), 0.0);
    while (f < edges.size() && edges[f].a == edges[e].a && edges[f].b == edges[e].b) {
      share[mesh.cell_body[edges[f].tet]] += tet_volume_of[edges[f].tet];
      ++f;
    }
    const int i = edges[e].a, j = edges[e].b;
    double d[3], l2 = 0;
    for (int a = 0; a < 3; ++a) {
      d[a] = P.position[3 * j + a] - P.position[3 * i + a];
      l2 += d[a] * d[a];
    }
    const double l = std::sqrt(l2);
    B.i.push_back(i);
    B.j.push_back(j);
    for (int a = 0; a < 3; ++a)
      B.geometry.push_back(d[a] / l);
    B.geometry.push_back(l);
    B.body.push_back(
        static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin()));
    double total = 0;
    for (double s : share)
      total += s;
    for (double s : share)
      edge_share.push_back(s / total);
    e = f;
  }
  const std::size_t nb = B.size();

  // Lattice coefficients: local per particle, global (Eq. 7) per body.
  std::vector<double> alpha_particle(n, 0.0);
  std::vector<double> body_l2(nbody, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    const double l2 = B.length(b) * B.length(b);
    alpha_particle[B.i[b]] += 0.5 * l2;
    alpha_particle[B.j[b]] += 0.5 * l2;
    body_l2[B.body[b]] += l2;
  }
  for (std::size_t p = 0; p < n; ++p)
    alpha_particle[p] /= P.volume[p];
  rep.body_alpha.assign(nbody, 0.0);
  for (int b = 0; b < nbody; ++b)
    rep.body_alpha[b] =
        rep.body_volume[b] > 0 ? lattice_coefficient(body_l2[b], rep.body_volume[b]) : 0.0;

  B.kn.assign(nb, 0.0);
  B.ks.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    const double alpha_bond = 0.5 * (alpha_particle[B.i[b]] + alpha_particle[B.j[b]]);
    for (int body = 0; body < nbody; ++body) {
      const double w = edge_share[b * nbody + body];
      if (w == 0) continue;
      const double a = alpha == AlphaMode::global ? rep.body_alpha[body] : alpha_bond;
      const SpringStiffness k = spring_stiffness(bodies[body].E, bodies[body].nu, a);
      B.kn[b] += w * (bodies[body].kn_factor * k.kn);
      B.ks[b] += w * (bodies[body].ks_factor * k.ks);
    }
  }

  permute_particles(L, morton_order(P.position));
  finalize_topology(L);
  if (report) *report = std::move(rep);
  return L;
}

} // namespace sb::lattice
