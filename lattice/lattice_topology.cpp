#include "lattice/lattice_topology.hpp"

#include "lattice/strain_stencil.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sb::lattice {
namespace {

template <class T>
std::vector<T> gather(const std::vector<T>& v, const std::vector<int>& order, int stride) {
  std::vector<T> out(order.size() * stride);
  for (std::size_t a = 0; a < order.size(); ++a)
    for (int c = 0; c < stride; ++c)
      out[a * stride + c] = v[static_cast<std::size_t>(order[a]) * stride + c];
  return out;
}

void apply_bond_order(Bonds& b, const std::vector<int>& order) {
  b.i = gather(b.i, order, 1);
  b.j = gather(b.j, order, 1);
  b.geometry = gather(b.geometry, order, 4);
  b.kn = gather(b.kn, order, 1);
  b.ks = gather(b.ks, order, 1);
  b.body = gather(b.body, order, 1);
  if (!b.threshold_factor.empty()) b.threshold_factor = gather(b.threshold_factor, order, 1);
}

// The bonds' order by (body, i, j): by i, then stably by body (two counting sorts), then each run
// of one (body, i) by j (a few bonds each). The keys are unique (one bond per edge), so this is the
// one order a comparison sort would give.
std::vector<int> bond_order(const Bonds& B, std::size_t n) {
  const std::size_t nb = B.size();
  int nbody = 0;
  for (int b : B.body)
    nbody = std::max(nbody, b + 1);
  const auto counting_sort = [nb](const std::vector<int>& key, std::size_t nkey,
                                  const std::vector<int>& in) {
    std::vector<int> start(nkey + 1, 0), out(nb);
    for (std::size_t b = 0; b < nb; ++b)
      ++start[key[b] + 1];
    for (std::size_t k = 0; k < nkey; ++k)
      start[k + 1] += start[k];
    for (int b : in)
      out[start[key[b]]++] = b;
    return out;
  };
  std::vector<int> order(nb);
  std::iota(order.begin(), order.end(), 0);
  order = counting_sort(B.body, nbody, counting_sort(B.i, n, order));
  for (std::size_t r = 0; r < nb;) {
    std::size_t e = r + 1;
    while (e < nb && B.body[order[e]] == B.body[order[r]] && B.i[order[e]] == B.i[order[r]])
      ++e;
    std::sort(order.begin() + r, order.begin() + e, [&](int a, int c) { return B.j[a] < B.j[c]; });
    r = e;
  }
  return order;
}

// Particle fields in the order `order` (a permutation or a subset of the old indices), and every
// particle index in bonds and faces renumbered through new_index (old -> new).
void reorder_particles(Lattice& L, const std::vector<int>& order,
                       const std::vector<int>& new_index) {
  auto& P = L.particles;
  P.position = gather(P.position, order, 3);
  P.mass = gather(P.mass, order, 1);
  P.volume = gather(P.volume, order, 1);
  P.body = gather(P.body, order, 1);
  P.mesh_node = gather(P.mesh_node, order, 1);
  if (!P.component.empty()) P.component = gather(P.component, order, 1);
  if (!P.on_surface.empty()) P.on_surface = gather(P.on_surface, order, 1);
  for (auto& v : L.bonds.i)
    v = new_index[v];
  for (auto& v : L.bonds.j)
    v = new_index[v];
  for (auto& v : L.boundary.vertex)
    v = new_index[v];
}

int find_root(std::vector<int>& parent, int a) {
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}

} // namespace

double Lattice::mean_bond_length() const {
  if (bonds.size() == 0) return 0.0;
  double sum = 0;
  for (std::size_t b = 0; b < bonds.size(); ++b)
    sum += bonds.length(b);
  return sum / static_cast<double>(bonds.size());
}

double Lattice::mean_nearest_spacing() const {
  const std::size_t n = particle_count();
  if (n == 0 || bonds.size() == 0) return 0.0;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const double l = bonds.length(b);
    for (int p : {bonds.i[b], bonds.j[b]})
      nearest[static_cast<std::size_t>(p)] = std::min(nearest[static_cast<std::size_t>(p)], l);
  }
  double sum = 0;
  std::size_t counted = 0;
  for (double l : nearest)
    if (std::isfinite(l)) sum += l, ++counted;
  return counted ? sum / static_cast<double>(counted) : 0.0;
}

void permute_particles(Lattice& L, const std::vector<int>& order) {
  std::vector<int> new_index(order.size());
  for (std::size_t a = 0; a < order.size(); ++a)
    new_index[order[a]] = static_cast<int>(a);
  reorder_particles(L, order, new_index);
}

void finalize_topology(Lattice& L, int threads) {
  Bonds& B = L.bonds;
  const std::size_t nb = B.size();
  const std::size_t n = L.particles.size();
  // Orient every bond i < j (flip the normal with it).
  for (std::size_t b = 0; b < nb; ++b)
    if (B.i[b] > B.j[b]) {
      std::swap(B.i[b], B.j[b]);
      for (int a = 0; a < 3; ++a)
        B.geometry[4 * b + a] = -B.geometry[4 * b + a];
    }
  apply_bond_order(B, bond_order(B, n));

  L.groups.clear();
  for (std::size_t b = 0; b < nb; ++b) {
    if (L.groups.empty() || L.groups.back().body != B.body[b])
      L.groups.push_back({B.body[b], b, b});
    L.groups.back().end = b + 1;
  }

  // CSR adjacency, each row sorted by neighbour.
  Adjacency& A = L.adjacency;
  A.row.assign(n + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    ++A.row[B.i[b] + 1];
    ++A.row[B.j[b] + 1];
  }
  for (std::size_t p = 0; p < n; ++p)
    A.row[p + 1] += A.row[p];
  A.neighbour.assign(2 * nb, -1);
  A.bond.assign(2 * nb, -1);
  std::vector<int> fill(A.row.begin(), A.row.end() - 1);
  for (std::size_t b = 0; b < nb; ++b) {
    const int i = B.i[b], j = B.j[b];
    A.neighbour[fill[i]] = j;
    A.bond[fill[i]++] = static_cast<int>(b);
    A.neighbour[fill[j]] = i;
    A.bond[fill[j]++] = static_cast<int>(b);
  }
  std::vector<std::pair<int, int>> entries;
  for (std::size_t p = 0; p < n; ++p) {
    const int r0 = A.row[p], r1 = A.row[p + 1];
    entries.clear();
    for (int q = r0; q < r1; ++q)
      entries.emplace_back(A.neighbour[q], A.bond[q]);
    std::sort(entries.begin(), entries.end());
    for (int q = r0; q < r1; ++q) {
      A.neighbour[q] = entries[q - r0].first;
      A.bond[q] = entries[q - r0].second;
    }
  }

  // Connected components of the bond graph.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t b = 0; b < nb; ++b) {
    const int ri = find_root(parent, B.i[b]), rj = find_root(parent, B.j[b]);
    if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
  }
  std::vector<int> label(n, -1);
  int next = 0;
  L.particles.component.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const int r = find_root(parent, static_cast<int>(p));
    if (label[r] < 0) label[r] = next++;
    L.particles.component[p] = label[r];
  }

  L.particles.on_surface.assign(n, 0);
  for (int v : L.boundary.vertex)
    L.particles.on_surface[v] = 1;

  L.stencil = build_strain_stencil(L.particles, L.adjacency, kStencilRankTolerance, threads);
}

std::size_t keep_particles(Lattice& L, const std::vector<unsigned char>& keep, int threads) {
  const std::size_t n = L.particles.size();
  std::vector<int> order, new_index(n, -1);
  for (std::size_t p = 0; p < n; ++p)
    if (keep[p]) {
      new_index[p] = static_cast<int>(order.size());
      order.push_back(static_cast<int>(p));
    }
  const std::size_t removed = n - order.size();
  // Bonds and faces between kept particles, in the old numbering first.
  std::vector<int> bond_keep;
  for (std::size_t b = 0; b < L.bonds.size(); ++b)
    if (keep[L.bonds.i[b]] && keep[L.bonds.j[b]]) bond_keep.push_back(static_cast<int>(b));
  apply_bond_order(L.bonds, bond_keep);
  BoundaryFaces faces;
  for (std::size_t f = 0; f < L.boundary.size(); ++f) {
    const int* v = &L.boundary.vertex[3 * f];
    if (keep[v[0]] && keep[v[1]] && keep[v[2]]) {
      faces.vertex.insert(faces.vertex.end(), v, v + 3);
      faces.normal.insert(faces.normal.end(), &L.boundary.normal[3 * f],
                          &L.boundary.normal[3 * f] + 3);
    }
  }
  L.boundary = std::move(faces);
  reorder_particles(L, order, new_index); // component, on_surface: recomputed below
  finalize_topology(L, threads);
  return removed;
}

} // namespace sb::lattice
