#include "lattice/surface_contact.hpp"

#include "workbench/base/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sb::lattice {
namespace {

constexpr double kFacing = -0.3;         // n_slave . n_face below this: the surfaces face
constexpr double kBarycentricTol = 5e-2; // projection on an edge counts for both faces
constexpr double kFaceTurn = 0.5;        // cos 60 degrees

std::uint64_t cell_key(long ix, long iy, long iz) {
  const auto m = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & 0x1fffff; };
  return m(ix) | m(iy) << 21 | m(iz) << 42;
}

void current(const Lattice& L, const double* u, int p, double* x) {
  for (int a = 0; a < 3; ++a)
    x[a] = L.particles.position[3 * p + a] + u[3 * p + a];
}

// A boundary triangle in the current configuration, seen from the point x: edges e1 = b - a,
// e2 = c - a, e3 = c - b, unit normal n ((b-a)x(c-a), outward), twice its area, the signed gap
// of x along n and the barycentric coordinates w of the projection of x (in-plane least squares).
struct FaceFrame {
  double e1[3], e2[3], e3[3], n[3];
  double area2 = 0, gap = 0, w[3] = {0, 0, 0};
  double d00 = 0, d11 = 0; // |e1|^2, |e2|^2
};

// False for a degenerate (zero-area) face.
bool face_frame(const Lattice& L, const double* u, const int* vertex, const double* x,
                FaceFrame& F) {
  double a[3], b[3], c[3], r[3];
  current(L, u, vertex[0], a);
  current(L, u, vertex[1], b);
  current(L, u, vertex[2], c);
  for (int k = 0; k < 3; ++k) {
    F.e1[k] = b[k] - a[k];
    F.e2[k] = c[k] - a[k];
    F.e3[k] = c[k] - b[k];
    r[k] = x[k] - a[k];
  }
  const double* e1 = F.e1;
  const double* e2 = F.e2;
  cross3(e1, e2, F.n);
  F.area2 = std::sqrt(F.n[0] * F.n[0] + F.n[1] * F.n[1] + F.n[2] * F.n[2]);
  if (!(F.area2 > 0)) return false;
  for (double& v : F.n)
    v /= F.area2;
  F.gap = r[0] * F.n[0] + r[1] * F.n[1] + r[2] * F.n[2];
  F.d00 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double d01 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  F.d11 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  const double d20 = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
  const double d21 = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
  const double den = F.d00 * F.d11 - d01 * d01;
  F.w[1] = (F.d11 * d20 - d01 * d21) / den;
  F.w[2] = (F.d00 * d21 - d01 * d20) / den;
  F.w[0] = 1.0 - F.w[1] - F.w[2];
  return true;
}

} // namespace

SurfaceContact::SurfaceContact(const Lattice& L, double factor) : L_(L), factor_(factor) {
  const std::size_t n = L.particle_count();
  const double d = L.mean_bond_length();
  depth_ = d;
  skin_ = 0.25 * d;
  entry_ = 0.25 * d;
  cell_size_ = 2.0 * d;
  // Per-particle outward normals (area weighted) from the outward-ordered boundary faces.
  std::vector<double> pn(3 * n, 0.0);
  const auto& X = L.particles.position;
  for (std::size_t f = 0; f < L.boundary.size(); ++f) {
    const int* v = &L.boundary.vertex[3 * f];
    const double* nr = &L.boundary.normal[3 * f];
    double e1[3], e2[3], c[3];
    for (int a = 0; a < 3; ++a) {
      e1[a] = X[3 * v[1] + a] - X[3 * v[0] + a];
      e2[a] = X[3 * v[2] + a] - X[3 * v[0] + a];
    }
    cross3(e1, e2, c);
    const double area2 = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        pn[3 * v[k] + a] += area2 * nr[a];
    face_component_.push_back(L.particles.component[v[0]]);
  }
  std::vector<int> components;
  for (std::size_t p = 0; p < n; ++p) {
    if (!L.particles.on_surface[p]) continue;
    const double len = std::sqrt(pn[3 * p] * pn[3 * p] + pn[3 * p + 1] * pn[3 * p + 1] +
                                 pn[3 * p + 2] * pn[3 * p + 2]);
    if (!(len > 0)) continue;
    slave_.push_back(static_cast<int>(p));
    for (int a = 0; a < 3; ++a)
      slave_normal_.push_back(pn[3 * p + a] / len);
    components.push_back(L.particles.component[p]);
  }
  // The vertices of the boundary faces (every slave among them), numbered in particle order.
  surface_row_.assign(n, -1);
  for (int v : L.boundary.vertex)
    surface_row_[v] = 0;
  int surface = 0;
  for (int& i : surface_row_)
    if (i == 0) i = surface++;
  // Each surface particle's own normal stiffness: how stiffly its bonds hold it to its body along
  // its outward normal n_p, sum over its bonds of k_n (n_b . n_p)^2.
  normal_k_.assign(surface, 0.0);
  for (std::size_t s = 0; s < slave_.size(); ++s) {
    const int p = slave_[s];
    const double* np = &slave_normal_[3 * s];
    for (int q = L.adjacency.row[p]; q < L.adjacency.row[p + 1]; ++q) {
      const int b = L.adjacency.bond[q];
      const auto nb = L.bonds.normal(static_cast<std::size_t>(b));
      const double c = nb[0] * np[0] + nb[1] * np[1] + nb[2] * np[2];
      normal_k_[surface_row_[p]] += L.bonds.kn[b] * c * c;
    }
  }
  std::sort(components.begin(), components.end());
  enabled_ = std::unique(components.begin(), components.end()) - components.begin() > 1;
  u_at_build_.assign(3 * slave_.size(), 0.0);
  int ncomp = 0;
  for (int c : L.particles.component)
    ncomp = std::max(ncomp, c + 1);
  comp_lo_.assign(3 * ncomp, 0.0);
  comp_hi_.assign(3 * ncomp, 0.0);
  last_gap_.assign(slave_.size(), 0.0);
  last_face_.assign(slave_.size(), -1);
  hits_.assign(slave_.size(), Hit{});
  cand_row_.assign(slave_.size() + 1, 0);
  bound_.assign(3 * static_cast<std::size_t>(surface), 0.0);
}

double SurfaceContact::pair_stiffness(std::size_t s, int f) const {
  const int* v = &L_.boundary.vertex[3 * f];
  const auto K = [&](int p) { return normal_k_[surface_row_[p]]; };
  const double k_face = (K(v[0]) + K(v[1]) + K(v[2])) / 3.0;
  return 0.5 * factor_ * std::min(K(slave_[s]), k_face);
}

std::vector<double> SurfaceContact::flush_bound() const {
  std::vector<double> rows(bound_.size(), 0.0);
  if (!enabled_) return rows;
  for (std::size_t s = 0; s < slave_.size(); ++s) {
    const double* n = &slave_normal_[3 * s];
    const int i = surface_row_[slave_[s]];
    const double k = factor_ * normal_k_[i]; // slave and vertex: twice one pair's k
    const double n1 =
        std::min(std::sqrt(3.0), std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]) + 0.3);
    for (int a = 0; a < 3; ++a)
      rows[3 * i + a] += 2.0 * k * std::min(1.0, std::abs(n[a]) + 0.15) * n1;
  }
  return rows;
}

bool SurfaceContact::near_other(const double* lo, const double* hi, int own) const {
  const int ncomp = static_cast<int>(comp_lo_.size() / 3);
  for (int c = 0; c < ncomp; ++c) {
    if (c == own) continue;
    bool overlap = true;
    for (int a = 0; a < 3; ++a)
      overlap = overlap && lo[a] <= comp_hi_[3 * c + a] && hi[a] >= comp_lo_[3 * c + a];
    if (overlap) return true;
  }
  return false;
}

bool SurfaceContact::update(const double* u, bool force, int threads) {
  if (!enabled_) return false;
  if (!force && rebuilds_ > 0) {
    double max2 = 0;
    for (std::size_t s = 0; s < slave_.size(); ++s) {
      const int p = slave_[s];
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double d = u[3 * p + a] - u_at_build_[3 * s + a];
        d2 += d * d;
      }
      max2 = std::max(max2, d2);
    }
    if (max2 < 0.25 * skin_ * skin_) return false;
  }
  ++rebuilds_;
  for (std::size_t s = 0; s < slave_.size(); ++s)
    for (int a = 0; a < 3; ++a)
      u_at_build_[3 * s + a] = u[3 * slave_[s] + a];

  // Bounding boxes of the components (current positions of their slaves): a face or slave far
  // from every other component cannot touch one before the next rebuild, so it is left out.
  const double grow = depth_ + skin_, h = cell_size_;
  std::fill(comp_lo_.begin(), comp_lo_.end(), std::numeric_limits<double>::max());
  std::fill(comp_hi_.begin(), comp_hi_.end(), std::numeric_limits<double>::lowest());
  for (std::size_t s = 0; s < slave_.size(); ++s) {
    const int c = L_.particles.component[slave_[s]];
    double x[3];
    current(L_, u, slave_[s], x);
    for (int a = 0; a < 3; ++a) {
      comp_lo_[3 * c + a] = std::min(comp_lo_[3 * c + a], x[a] - grow);
      comp_hi_[3 * c + a] = std::max(comp_hi_[3 * c + a], x[a] + grow);
    }
  }
  const int nt = std::max(1, threads);
  scans_.resize(nt);
  // The faces on one thread, straight into the cell list (a few per cent of a rebuild; per-thread
  // lists and their merge would hold the list twice).
  const double half_extent = scan_faces(u, grow);
  std::sort(cell_faces_.begin(), cell_faces_.end());
  const int ncomp = static_cast<int>(comp_lo_.size() / 3);
  cell_keys_.resize(cell_faces_.size());
  component_cells_.assign(ncomp + 1, 0);
  for (std::size_t e = 0; e < cell_faces_.size(); ++e) {
    cell_keys_[e] = cell_faces_[e].cell;
    ++component_cells_[cell_faces_[e].component + 1];
  }
  for (int c = 0; c < ncomp; ++c)
    component_cells_[c + 1] += component_cells_[c];
  if (half_extent > h) {
    // A face larger than the cells (a coarse region): grow the cells and start again.
    cell_size_ = 1.01 * half_extent;
    --rebuilds_;
    return update(u, true, threads);
  }

  // The slaves in contiguous ranges per thread, then merged in slave order.
  const std::size_t ns = slave_.size();
#pragma omp parallel for num_threads(nt) schedule(static, 1)
  for (int t = 0; t < nt; ++t)
    scan_slaves(u, ns * t / nt, ns * (t + 1) / nt, scans_[t]);
  cand_face_.clear();
  std::fill(bound_.begin(), bound_.end(), 0.0);
  std::size_t s = 0;
  for (const SlaveScan& scan : scans_) {
    int f0 = 0, v0 = 0;
    for (std::size_t k = 0; k < scan.face_end.size(); ++k, ++s) {
      cand_row_[s] = static_cast<int>(cand_face_.size());
      cand_face_.insert(cand_face_.end(), scan.faces.begin() + f0,
                        scan.faces.begin() + scan.face_end[k]);
      f0 = scan.face_end[k];
      const int i = surface_row_[slave_[s]];
      for (int a = 0; a < 3; ++a)
        bound_[3 * i + a] += scan.rows[3 * k + a];
      for (; v0 < scan.vertex_end[k]; ++v0)
        for (int a = 0; a < 3; ++a)
          bound_[3 * scan.vertex[v0] + a] += scan.vertex_rows[3 * v0 + a];
    }
  }
  cand_row_[slave_.size()] = static_cast<int>(cand_face_.size());
  return true;
}

// Grown boxes of the faces and, for those near another component, their cell entries; returns
// the largest half-extent of those boxes.
double SurfaceContact::scan_faces(const double* u, double grow) {
  const double h = cell_size_;
  const long nf = static_cast<long>(L_.boundary.vertex.size() / 3);
  double half_extent = 0;
  std::vector<CellFace>& cells = cell_faces_;
  cells.clear();
  CellFace e;
  for (long f = 0; f < nf; ++f) {
    for (int a = 0; a < 3; ++a) {
      e.lo[a] = std::numeric_limits<double>::max();
      e.hi[a] = std::numeric_limits<double>::lowest();
    }
    for (int k = 0; k < 3; ++k) {
      double x[3];
      current(L_, u, L_.boundary.vertex[3 * f + k], x);
      for (int a = 0; a < 3; ++a) {
        e.lo[a] = std::min(e.lo[a], x[a] - grow);
        e.hi[a] = std::max(e.hi[a], x[a] + grow);
      }
    }
    if (!near_other(e.lo, e.hi, face_component_[f])) continue;
    // One entry per face, in the cell of its box centre; slaves look at the 27 cells around
    // theirs, which covers every grown box as long as its half-extent is below the cell size.
    long key[3];
    for (int a = 0; a < 3; ++a) {
      key[a] = static_cast<long>(std::floor(0.5 * (e.lo[a] + e.hi[a]) / h));
      half_extent = std::max(half_extent, 0.5 * (e.hi[a] - e.lo[a]));
    }
    e.component = face_component_[f];
    e.face = static_cast<int>(f);
    e.cell = cell_key(key[0], key[1], key[2]);
    cells.push_back(e);
  }
  return half_extent;
}

void SurfaceContact::scan_slaves(const double* u, std::size_t s0, std::size_t s1,
                                 SlaveScan& scan) const {
  const std::size_t n = normal_k_.size(); // surface particles
  if (scan.mark.size() != n) {
    scan.mark.assign(n, -1);
    scan.scratch_rows.assign(3 * n, 0.0);
  }
  scan.faces.clear();
  scan.face_end.clear();
  scan.vertex.clear();
  scan.vertex_end.clear();
  scan.vertex_rows.clear();
  scan.rows.clear();
  const double h = cell_size_;
  const int ncomp = static_cast<int>(component_cells_.size()) - 1;
  // The 27 cells' entry ranges of each other component, kept while the slaves (in particle
  // order, which is spatially sorted) stay in one cell.
  std::vector<std::pair<int, int>> ranges(27 * static_cast<std::size_t>(ncomp));
  long cached[3] = {0, 0, 0};
  int cached_component = -1;
  for (std::size_t s = s0; s < s1; ++s) {
    const int p = slave_[s];
    const int own = L_.particles.component[p];
    double x[3];
    current(L_, u, p, x);
    double slave_rows[3] = {0, 0, 0};
    const std::size_t first_vertex = scan.vertex.size();
    if (near_other(x, x, own)) {
      const long c3[3] = {static_cast<long>(std::floor(x[0] / h)),
                          static_cast<long>(std::floor(x[1] / h)),
                          static_cast<long>(std::floor(x[2] / h))};
      if (own != cached_component || c3[0] != cached[0] || c3[1] != cached[1] ||
          c3[2] != cached[2]) {
        for (int c = 0; c < ncomp; ++c)
          for (int cell = 0; cell < 27 && c != own; ++cell) {
            const std::uint64_t key =
                cell_key(c3[0] + cell % 3 - 1, c3[1] + (cell / 3) % 3 - 1, c3[2] + cell / 9 - 1);
            const auto first = cell_keys_.begin() + component_cells_[c];
            const auto last = cell_keys_.begin() + component_cells_[c + 1];
            const auto [b, e] = std::equal_range(first, last, key);
            ranges[27 * c + cell] = {static_cast<int>(b - cell_keys_.begin()),
                                     static_cast<int>(e - cell_keys_.begin())};
          }
        cached_component = own;
        std::copy(c3, c3 + 3, cached);
      }
      const double* nsl = &slave_normal_[3 * s];
      for (int c = 0; c < ncomp; ++c) {
        if (c == own) continue;
        for (int cell = 0; cell < 27; ++cell)
          for (int q = ranges[27 * c + cell].first; q < ranges[27 * c + cell].second; ++q) {
            const CellFace& e = cell_faces_[q];
            bool inside = true;
            for (int a = 0; a < 3; ++a)
              inside = inside && x[a] >= e.lo[a] && x[a] <= e.hi[a];
            if (!inside) continue;
            const double* nf = &L_.boundary.normal[3 * e.face];
            if (nf[0] * nsl[0] + nf[1] * nsl[1] + nf[2] * nsl[2] > kFacing) continue;
            // Only faces the slave can reach before the next rebuild become candidates.
            if (add_to_bound(s, e.face, x, u, slave_rows, scan)) scan.faces.push_back(e.face);
          }
      }
    }
    scan.face_end.push_back(static_cast<int>(scan.faces.size()));
    scan.rows.insert(scan.rows.end(), slave_rows, slave_rows + 3);
    // The touched vertices' rows (max over this slave's faces), in the order first touched.
    for (std::size_t k = first_vertex; k < scan.vertex.size(); ++k) {
      const int v = scan.vertex[k];
      for (int a = 0; a < 3; ++a) {
        scan.vertex_rows.push_back(scan.scratch_rows[3 * v + a]);
        scan.scratch_rows[3 * v + a] = 0.0;
      }
      scan.mark[v] = -1;
    }
    scan.vertex_end.push_back(static_cast<int>(scan.vertex.size()));
  }
}

// Gershgorin rows of slave s touching face f at some moment before the next rebuild. Within a
// rebuild interval the slave moves at most skin relative to the face, so it can only touch f if
// its gap now is within (-depth - skin, skin) and its barycentric coordinates are not below
// -(tolerance + skin / altitude). Touching f it gives its own rows 2 k |n_a| |n|_1 and vertex v
// the rows 2 k w_v |n_a| |n|_1 (w_v <= its coordinate now + skin / altitude_v); the normal may
// rotate a little from the face's current normal (allowance 0.15 per component).
bool SurfaceContact::add_to_bound(std::size_t s, int f, const double* x, const double* u,
                                  double* slave_rows, SlaveScan& scan) const {
  FaceFrame F;
  if (!face_frame(L_, u, &L_.boundary.vertex[3 * f], x, F)) return false;
  if (F.gap > skin_ || F.gap < -depth_ - skin_) return false;
  const double* n = F.n;
  const double* w = F.w;
  const double* e3 = F.e3;
  const double area2 = F.area2;
  const double d00 = F.d00, d11 = F.d11;
  // Altitude of vertex v = 2 area / |opposite edge|.
  const double opposite[3] = {std::sqrt(e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]),
                              std::sqrt(d11), std::sqrt(d00)};
  double reach[3];
  for (int v = 0; v < 3; ++v) {
    reach[v] = skin_ * opposite[v] / area2;
    if (w[v] < -(kBarycentricTol + reach[v])) return false;
  }
  const double k = pair_stiffness(s, f);
  const double n1 =
      std::min(std::sqrt(3.0), std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]) + 0.3);
  double rows[3];
  for (int a2 = 0; a2 < 3; ++a2) {
    rows[a2] = 2.0 * k * std::min(1.0, std::abs(n[a2]) + 0.15) * n1;
    slave_rows[a2] = std::max(slave_rows[a2], rows[a2]);
  }
  for (int v = 0; v < 3; ++v) {
    const int q = surface_row_[L_.boundary.vertex[3 * f + v]];
    const double wmax = std::min(1.0, std::max(0.0, w[v]) + reach[v] + kBarycentricTol);
    if (scan.mark[q] != static_cast<int>(s)) {
      scan.mark[q] = static_cast<int>(s);
      scan.vertex.push_back(q);
    }
    for (int a2 = 0; a2 < 3; ++a2)
      scan.scratch_rows[3 * q + a2] = std::max(scan.scratch_rows[3 * q + a2], wmax * rows[a2]);
  }
  return true;
}

bool SurfaceContact::test_face(const double* u, const double* x, int f, double last,
                               bool was_in_contact, Hit& hit, double& jump) const {
  FaceFrame F;
  if (!face_frame(L_, u, &L_.boundary.vertex[3 * f], x, F)) return false;
  const double* n = F.n;
  // A face turned by more than 60 degrees (crushed or inverted by a flowing body) is no surface
  // any more.
  const double* nr = &L_.boundary.normal[3 * f];
  if (n[0] * nr[0] + n[1] * nr[1] + n[2] * nr[2] < kFaceTurn) return false;
  const double g = F.gap;
  if (g >= 0 || g <= -depth_) return false;
  jump = was_in_contact ? std::abs(g - last) : -g;
  if (jump > entry_) return false;
  const double wa = F.w[0], wb = F.w[1], wc = F.w[2];
  if (wa < -kBarycentricTol || wb < -kBarycentricTol || wc < -kBarycentricTol) return false;
  // Clamp and renormalise so the reaction weights are a partition of unity in [0, 1].
  const double w[3] = {std::max(wa, 0.0), std::max(wb, 0.0), std::max(wc, 0.0)};
  const double ws = w[0] + w[1] + w[2];
  hit.face = f;
  hit.g = g;
  for (int k = 0; k < 3; ++k) {
    hit.w[k] = w[k] / ws;
    hit.n[k] = n[k];
  }
  return true;
}

bool SurfaceContact::find_contact(const double* u, std::size_t s, Hit& hit) const {
  // Continuity: a slave that was not in contact may only start one near the surface (gap above
  // -entry_); one in contact only continues on a face whose gap is within entry_ of the last one
  // (a slave sliding under a neighbouring face deep inside a crushed body would otherwise get a
  // sudden large penalty force, i.e. energy from nowhere). A slave in contact keeps its face as
  // long as it can (the overlap of neighbouring faces by the barycentric tolerance gives the
  // switch some hysteresis), which also spares the search.
  const double last = last_gap_[s];
  const bool was_in_contact = last < 0;
  double x[3];
  current(L_, u, slave_[s], x);
  double jump = 0;
  if (was_in_contact && last_face_[s] >= 0 &&
      test_face(u, x, last_face_[s], last, was_in_contact, hit, jump))
    return true;
  bool found = false;
  double best_jump = 0;
  Hit trial;
  for (int q = cand_row_[s]; q < cand_row_[s + 1]; ++q) {
    if (!test_face(u, x, cand_face_[q], last, was_in_contact, trial, jump)) continue;
    if (found && jump >= best_jump) continue;
    hit = trial;
    best_jump = jump;
    found = true;
  }
  return found;
}

std::size_t SurfaceContact::add_forces(const double* u, double* force, int threads) {
  if (!enabled_) return 0;
  // The search, the costly part, slave by slave in parallel (each reads only its own history);
  // then the forces, in slave order.
  const long ns = static_cast<long>(slave_.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (long s = 0; s < ns; ++s) {
    Hit& hit = hits_[s];
    if (cand_row_[s] == cand_row_[s + 1] || !find_contact(u, s, hit)) hit.face = -1;
  }
  std::size_t active = 0;
  for (std::size_t s = 0; s < slave_.size(); ++s) {
    const Hit& hit = hits_[s];
    if (hit.face < 0) {
      last_gap_[s] = 0;
      last_face_[s] = -1;
      continue;
    }
    last_gap_[s] = hit.g;
    last_face_[s] = hit.face;
    ++active;
    const double k = pair_stiffness(s, hit.face);
    const int p = slave_[s];
    for (int a = 0; a < 3; ++a) {
      const double F = -k * hit.g * hit.n[a];
      force[3 * p + a] += F;
      for (int v = 0; v < 3; ++v)
        force[3 * L_.boundary.vertex[3 * hit.face + v] + a] -= hit.w[v] * F;
    }
  }
  return active;
}

double SurfaceContact::force_on(int component, int axis) const {
  if (!enabled_) return 0.0;
  double sum = 0;
  for (std::size_t s = 0; s < hits_.size(); ++s) {
    const Hit& hit = hits_[s];
    if (hit.face < 0) continue;
    // The slave gets F = -k g n, the face's vertices -F between them.
    const double F = -pair_stiffness(s, hit.face) * hit.g * hit.n[axis];
    if (L_.particles.component[slave_[s]] == component) sum += F;
    if (face_component_[hit.face] == component) sum -= F;
  }
  return sum;
}

double SurfaceContact::energy(const double* u) const {
  if (!enabled_) return 0.0;
  double e = 0;
  for (std::size_t s = 0; s < slave_.size(); ++s) {
    if (cand_row_[s] == cand_row_[s + 1]) continue;
    Hit hit;
    if (find_contact(u, s, hit)) e += 0.5 * pair_stiffness(s, hit.face) * hit.g * hit.g;
  }
  return e;
}

} // namespace sb::lattice
