#include "lattice/lattice_build.hpp"

#include "lattice/lattice_topology.hpp"
#include "lattice/morton_order.hpp"
#include "lattice/spring_stiffness.hpp"
#include "workbench/base/error.hpp"
#include "workbench/base/vec3.hpp"
#include "workbench/geometry/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>

namespace sb::lattice {

namespace {

// The tets around each particle (CSR, each row in ascending tet order): the edges and faces are
// walked from their smallest vertex, so no list of all 6 edges and 4 faces per tet is ever held
// (that list and its sort were the build's peak memory: about 1 KB per particle).
struct TetsAroundParticles {
  std::vector<int> row; // particle p's tets: tet[row[p]] .. tet[row[p+1]-1]
  std::vector<int> tet;
};

TetsAroundParticles tets_around(const std::vector<int>& tet_particles, std::size_t n) {
  TetsAroundParticles T;
  T.row.assign(n + 1, 0);
  for (int p : tet_particles)
    ++T.row[p + 1];
  for (std::size_t p = 0; p < n; ++p)
    T.row[p + 1] += T.row[p];
  T.tet.resize(tet_particles.size());
  std::vector<int> fill(T.row.begin(), T.row.end() - 1);
  for (std::size_t q = 0; q < tet_particles.size(); ++q)
    T.tet[fill[tet_particles[q]]++] = static_cast<int>(q / 4);
  return T;
}

// Calls edge(j, first, last) for every mesh edge (a, j) with j > a, in ascending j; [first, last)
// are its (j, tet) pairs, the tets that hold it in ascending order (`near` is their scratch).
template <class Edge>
void for_each_edge_from(int a, const TetsAroundParticles& T, const std::vector<int>& tet_particles,
                        std::vector<std::pair<int, int>>& near, Edge edge) {
  near.clear();
  for (int q = T.row[a]; q < T.row[a + 1]; ++q) {
    const int c = T.tet[q];
    for (int k = 0; k < 4; ++k)
      if (tet_particles[4 * c + k] > a) near.emplace_back(tet_particles[4 * c + k], c);
  }
  std::sort(near.begin(), near.end());
  for (std::size_t e = 0; e < near.size();) {
    std::size_t f = e;
    while (f < near.size() && near[f].first == near[e].first)
      ++f;
    edge(near[e].first, near.begin() + e, near.begin() + f);
    e = f;
  }
}

// Boundary faces (held by one tet), each found from its smallest vertex a: the faces of a's tets
// that start at a, as (second, third, opposite vertex), sorted; a face listed once is on the
// boundary. Vertex order and normal such that (b - a) x (c - a) points away from the tet's fourth
// vertex.
void add_boundary_faces_from(int a0, int a1, const TetsAroundParticles& T,
                             const std::vector<int>& tet_particles,
                             const std::vector<double>& position, BoundaryFaces& boundary) {
  std::vector<std::array<int, 3>> faces;
  for (int a = a0; a < a1; ++a) {
    faces.clear();
    for (int q = T.row[a]; q < T.row[a + 1]; ++q) {
      const int* v = &tet_particles[4 * T.tet[q]];
      // The three faces through a: a is the smallest vertex of the one opposite v[skip] when the
      // other two are both above it.
      for (int skip = 0; skip < 4; ++skip) {
        if (v[skip] == a) continue;
        int other[2], m = 0;
        for (int k = 0; k < 4; ++k)
          if (k != skip && v[k] != a) other[m++] = v[k];
        if (other[0] > a && other[1] > a)
          faces.push_back({std::min(other[0], other[1]), std::max(other[0], other[1]), v[skip]});
      }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t q = 0; q < faces.size(); ++q) {
      const auto same = [&](std::size_t r) {
        return r < faces.size() && faces[r][0] == faces[q][0] && faces[r][1] == faces[q][1];
      };
      if ((q > 0 && same(q - 1)) || same(q + 1)) continue; // interior face: held by two tets
      const int f[4] = {a, faces[q][0], faces[q][1], faces[q][2]};
      const double* x0 = &position[3 * f[0]];
      const double* x1 = &position[3 * f[1]];
      const double* x2 = &position[3 * f[2]];
      const double* xo = &position[3 * f[3]];
      const double e1[3] = {x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]};
      const double e2[3] = {x2[0] - x0[0], x2[1] - x0[1], x2[2] - x0[2]};
      double nrm[3];
      cross3(e1, e2, nrm);
      const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      const double side =
          nrm[0] * (xo[0] - x0[0]) + nrm[1] * (xo[1] - x0[1]) + nrm[2] * (xo[2] - x0[2]);
      const double s = (side > 0 ? -1.0 : 1.0) / len;
      const int order[3] = {f[0], side > 0 ? f[2] : f[1], side > 0 ? f[1] : f[2]};
      boundary.vertex.insert(boundary.vertex.end(), order, order + 3);
      for (int c = 0; c < 3; ++c)
        boundary.normal.push_back(nrm[c] * s);
    }
  }
}

// A walk in chunks of the smallest vertex a, contiguous and in order: each round the threads walk
// one chunk each into their own list, then the lists are appended in chunk order, so the result
// is the serial walk's (the same lattice for any thread count) and the lists in flight stay a
// small fraction of it (64 chunks per thread). Used for the boundary faces; the edge walk stays
// serial: on two threads it gained 0.01-0.05 s of its 0.24 s on the headline, and its lists in
// flight (44 bytes a bond) added 27 MB to the peak memory at d = 0.7 mm.
constexpr int kChunksPerThread = 64;

// `part` holds one list per thread (its size is the thread count); each walk clears its list.
template <class Part, class Walk, class Append>
void walk_in_chunks(int n, std::vector<Part>& part, Walk walk, Append append) {
  const int nt = static_cast<int>(part.size());
  const int chunks = kChunksPerThread * nt;
  const auto bound = [&](int c) { return static_cast<int>(std::int64_t{n} * c / chunks); };
  for (int c0 = 0; c0 < chunks; c0 += nt) {
#pragma omp parallel for num_threads(nt) schedule(static, 1)
    for (int t = 0; t < nt; ++t)
      walk(bound(c0 + t), bound(c0 + t + 1), part[t]);
    for (int t = 0; t < nt; ++t)
      append(part[t]);
  }
}

void add_boundary_faces(const TetsAroundParticles& T, const std::vector<int>& tet_particles,
                        const std::vector<double>& position, int threads, BoundaryFaces& boundary) {
  const int n = static_cast<int>(T.row.size()) - 1;
  std::vector<BoundaryFaces> part(std::max(1, threads));
  walk_in_chunks(
      n, part,
      [&](int a0, int a1, BoundaryFaces& out) {
        out.vertex.clear();
        out.normal.clear();
        add_boundary_faces_from(a0, a1, T, tet_particles, position, out);
      },
      [&](const BoundaryFaces& f) {
        boundary.vertex.insert(boundary.vertex.end(), f.vertex.begin(), f.vertex.end());
        boundary.normal.insert(boundary.normal.end(), f.normal.begin(), f.normal.end());
      });
}

// What the edge walk gives beside the bonds: the lattice coefficients' sums (Eq. 5-7) and the
// volume shares of the bonds between bodies.
struct EdgeBonds {
  std::vector<double> alpha_particle; // local alpha: sum of l^2 / 2 over the bonds, / volume
  std::vector<double> body_l2;        // global alpha (Eq. 7): sum of l^2 over each body's bonds
  std::vector<std::size_t> mixed_bond;
  std::vector<double> mixed_share; // nbody per mixed bond, fractions of the bond's volume
};

// Unique edges (bonds, a < j) with the volume each body contributes to them. A bond inside one
// body takes that body's springs; the shares of a bond between bodies are kept for its mix (few:
// the interfaces' edges).
EdgeBonds add_bonds_from_edges(const TetsAroundParticles& T, const std::vector<int>& tet_particles,
                               const std::vector<double>& tet_volume,
                               const std::vector<int>& cell_body, int nbody, const Particles& P,
                               Bonds& B) {
  const std::size_t n = P.mesh_node.size();
  EdgeBonds e;
  e.alpha_particle.assign(n, 0.0);
  e.body_l2.assign(nbody, 0.0);
  std::vector<std::pair<int, int>> near;
  std::vector<double> share(nbody);
  const std::size_t ntet = tet_volume.size();
  const std::size_t expected = ntet + ntet / 4; // a Delaunay mesh has about 1.2 edges per tet
  B.i.reserve(expected);
  B.j.reserve(expected);
  B.geometry.reserve(4 * expected);
  B.body.reserve(expected);
  for (int a = 0; a < static_cast<int>(n); ++a)
    for_each_edge_from(a, T, tet_particles, near, [&](int j, auto first, auto last) {
      std::fill(share.begin(), share.end(), 0.0);
      for (auto t = first; t != last; ++t)
        share[cell_body[t->second]] += tet_volume[t->second];
      const int body =
          static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
      if (std::count(share.begin(), share.end(), 0.0) != nbody - 1) {
        double total = 0;
        for (double s : share)
          total += s;
        e.mixed_bond.push_back(B.i.size());
        for (double s : share)
          e.mixed_share.push_back(s / total);
      }
      const auto [d, l] = reference_bond(P.position, a, j);
      B.i.push_back(a);
      B.j.push_back(j);
      for (int c = 0; c < 3; ++c)
        B.geometry.push_back(d[c] / l);
      B.geometry.push_back(l);
      B.body.push_back(body);
      e.alpha_particle[a] += 0.5 * l * l;
      e.alpha_particle[j] += 0.5 * l * l;
      e.body_l2[body] += l * l;
    });
  for (std::size_t p = 0; p < n; ++p)
    e.alpha_particle[p] /= P.volume[p];
  return e;
}

// Eq. 5-6: each bond's k_n and k_s from its body's card and alpha (local: the mean of its two
// particles'; global: its body's), a bond between bodies the share-weighted mix of theirs.
void assign_spring_stiffness(const EdgeBonds& e, const std::vector<BodyElastic>& bodies,
                             AlphaMode alpha, const std::vector<double>& body_alpha, Bonds& B) {
  const int nbody = static_cast<int>(bodies.size());
  const std::size_t nb = B.size();
  B.kn.assign(nb, 0.0);
  B.ks.assign(nb, 0.0);
  std::vector<double> own(nbody);
  for (std::size_t b = 0, mixed = 0; b < nb; ++b) {
    const double* w = own.data();
    if (mixed < e.mixed_bond.size() && e.mixed_bond[mixed] == b) {
      w = &e.mixed_share[nbody * mixed++];
    } else {
      std::fill(own.begin(), own.end(), 0.0);
      own[B.body[b]] = 1.0;
    }
    const double alpha_bond = 0.5 * (e.alpha_particle[B.i[b]] + e.alpha_particle[B.j[b]]);
    double kn = B.kn[b], ks = B.ks[b]; // summed in double, stored (rounded) once
    for (int body = 0; body < nbody; ++body) {
      if (w[body] == 0) continue;
      const double al = alpha == AlphaMode::global ? body_alpha[body] : alpha_bond;
      const SpringStiffness k = spring_stiffness(bodies[body].E, bodies[body].nu, al);
      kn += w[body] * (bodies[body].kn_factor * k.kn);
      ks += w[body] * (bodies[body].ks_factor * k.ks);
    }
    B.kn[b] = static_cast<BondScalar>(kn);
    B.ks[b] = static_cast<BondScalar>(ks);
  }
}

} // namespace

Lattice build_lattice(const Mesh& mesh, const std::vector<BodyElastic>& bodies, AlphaMode alpha,
                      BuildReport* report, int threads) {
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

  // The build's scratch (the tets as particles, their volumes, the tets around each particle) is
  // released before the topology's sweeps.
  {
    std::vector<double> tet_volume_of(ntet); // |volume| of each tet, for the edges' shares
    std::vector<int> tet_particles(4 * ntet);
    for (std::size_t c = 0; c < ntet; ++c) {
      const int body = mesh.cell_body[c];
      if (body < 0 || body >= nbody)
        throw InputError(fmt::format("lattice: cell {} has body index {} (of {})", c, body, nbody));
      int* v = &tet_particles[4 * c];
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
    }
    std::vector<int>().swap(particle_of);
    P.body.assign(n, 0);
    for (std::size_t p = 0; p < n; ++p) {
      int best = 0;
      for (int b = 1; b < nbody; ++b)
        if (body_share[p * nbody + b] > body_share[p * nbody + best]) best = b;
      P.body[p] = best;
    }
    std::vector<double>().swap(body_share);
    const TetsAroundParticles T = tets_around(tet_particles, n);

    add_boundary_faces(T, tet_particles, P.position, threads, L.boundary);

    const EdgeBonds edges =
        add_bonds_from_edges(T, tet_particles, tet_volume_of, mesh.cell_body, nbody, P, L.bonds);
    rep.body_alpha.assign(nbody, 0.0);
    for (int b = 0; b < nbody; ++b)
      rep.body_alpha[b] =
          rep.body_volume[b] > 0 ? lattice_coefficient(edges.body_l2[b], rep.body_volume[b]) : 0.0;
    assign_spring_stiffness(edges, bodies, alpha, rep.body_alpha, L.bonds);
  }

  permute_particles(L, morton_order(P.position));
  finalize_topology(L, threads);
  if (report) *report = std::move(rep);
  return L;
}

} // namespace sb::lattice
