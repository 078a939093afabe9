#include "lattice/stable_time_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sb::lattice {
namespace {

using Block = std::array<double, 9>; // row-major 3x3

// (l/2) P M with M = 1/2 [(g.n) I + g (x) n], P = I - n (x) n.
Block strain_block(const StencilScalar* g, const double* n, double l) {
  const double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  double Pg[3];
  for (int a = 0; a < 3; ++a)
    Pg[a] = g[a] - gn * n[a];
  Block B;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) {
      const double P = (a == c ? 1.0 : 0.0) - n[a] * n[c];
      B[3 * a + c] = 0.25 * l * (gn * P + Pg[a] * n[c]);
    }
  return B;
}

// Row sums of a c n n^T coupling along bond b (a normal spring c = k, a dashpot c = c_b): 2 c
// |n_a| |n|_1 on each end's three rows (the diagonal block and the off-diagonal one).
void add_axial_rows(const Bonds& B, std::size_t b, double c, double* rows) {
  const auto nb = B.normal(b);
  const double n1 = std::abs(nb[0]) + std::abs(nb[1]) + std::abs(nb[2]);
  for (int a = 0; a < 3; ++a) {
    const double r = 2.0 * c * std::abs(nb[a]) * n1;
    rows[3 * B.i[b] + a] += r;
    rows[3 * B.j[b] + a] += r;
  }
}

// Adds the row sums of bonds [b0, b1) to rows (3 per particle).
void add_bond_rows(const Lattice& L, ShearForm form, const std::vector<double>& tangent_factor,
                   std::size_t b0, std::size_t b1, double* rows) {
  const std::size_t n = L.particle_count();
  const auto& B = L.bonds;
  const auto& A = L.adjacency;
  const StencilScalar* g = L.stencil.grad.data();
  std::vector<int> slot(n, -1);
  std::vector<int> support;
  std::vector<Block> blocks;
  for (std::size_t b = b0; b < b1; ++b) {
    const auto nb = B.normal(b);
    const double t = tangent_factor.empty() ? 1.0 : tangent_factor[B.body[b]];
    add_axial_rows(B, b, t * B.kn[b], rows);
    const double ks = std::abs(B.ks[b]);
    if (ks == 0 || form == ShearForm::none) continue;
    // Blocks of S_b over its support (both ends' stencils), merged per particle.
    support.clear();
    blocks.clear();
    const auto add = [&](int p, const Block& blk, double sign) {
      if (slot[p] < 0) {
        slot[p] = static_cast<int>(support.size());
        support.push_back(p);
        blocks.push_back(Block{});
      }
      Block& dst = blocks[slot[p]];
      for (int k = 0; k < 9; ++k)
        dst[k] += sign * blk[k];
    };
    for (int end : {B.i[b], B.j[b]})
      for (int q = A.row[end]; q < A.row[end + 1]; ++q) {
        const Block blk = strain_block(g + 3 * q, nb.data(), B.length(b));
        add(A.neighbour[q], blk, 1.0);
        add(end, blk, -1.0);
      }
    double w[3] = {0, 0, 0}; // |S_b| 1
    for (const Block& blk : blocks)
      for (int a = 0; a < 3; ++a)
        w[a] += std::abs(blk[3 * a]) + std::abs(blk[3 * a + 1]) + std::abs(blk[3 * a + 2]);
    if (form == ShearForm::conservative) {
      for (std::size_t s = 0; s < support.size(); ++s)
        for (int c = 0; c < 3; ++c) {
          double r = 0;
          for (int a = 0; a < 3; ++a)
            r += std::abs(blocks[s][3 * a + c]) * w[a];
          rows[3 * support[s] + c] += ks * r;
        }
    } else {
      for (int a = 0; a < 3; ++a) {
        rows[3 * B.i[b] + a] += ks * w[a];
        rows[3 * B.j[b] + a] += ks * w[a];
      }
    }
    for (int p : support)
      slot[p] = -1;
  }
}

} // namespace

std::vector<double> bonded_stiffness_bound(const Lattice& L, ShearForm form,
                                           const std::vector<double>& tangent_factor, int threads) {
  // Fixed chunks of bonds, each into its own rows, summed in chunk order: the same bound for
  // any thread count. The chunks run in waves of one per thread, so only that many partial row
  // sets are held at a time (not one per chunk).
  constexpr int chunks = 8;
  const int nt = std::min(chunks, std::max(1, threads));
  const std::size_t n3 = 3 * L.particle_count(), nb = L.bond_count();
  std::vector<double> rows(n3, 0.0), partial(static_cast<std::size_t>(nt) * n3);
  for (int wave = 0; wave < chunks; wave += nt) {
    const int in_wave = std::min(nt, chunks - wave);
    std::fill(partial.begin(), partial.end(), 0.0);
#pragma omp parallel for num_threads(nt) schedule(static, 1)
    for (int k = 0; k < in_wave; ++k) {
      const int c = wave + k;
      add_bond_rows(L, form, tangent_factor, nb * c / chunks, nb * (c + 1) / chunks,
                    partial.data() + n3 * k);
    }
    for (int k = 0; k < in_wave; ++k) {
      const double* p = partial.data() + n3 * k;
      if (wave + k == 0)
        std::copy(p, p + n3, rows.begin());
      else
        for (std::size_t r = 0; r < n3; ++r)
          rows[r] += p[r];
    }
  }
  return rows;
}

namespace {

// max over rows of row(p, a) / m_p.
template <class Row> RowRatio largest_row_ratio(const std::vector<double>& mass, Row row) {
  RowRatio t;
  for (std::size_t p = 0; p < mass.size(); ++p)
    for (int a = 0; a < 3; ++a) {
      const double r = row(p, a) / mass[p];
      if (r > t.value) {
        t.value = r;
        t.particle = static_cast<int>(p);
      }
    }
  return t;
}

TimeStepBound bound_of(const RowRatio& r) {
  TimeStepBound t;
  t.critical_particle = r.particle;
  t.omega_max = std::sqrt(r.value);
  t.dt_critical = r.value > 0 ? 2.0 / t.omega_max : 0.0;
  return t;
}

// Particle p's extra row a (0 where it has none).
double extra_row(const std::vector<double>& extra, const std::vector<int>& extra_index,
                 std::size_t p, int a) {
  const int e = extra_index.empty() ? -1 : extra_index[p];
  return e < 0 ? 0.0 : extra[3 * static_cast<std::size_t>(e) + a];
}

} // namespace

TimeStepBound time_step_bound(const std::vector<double>& bonded, const std::vector<double>& mass) {
  return bound_of(largest_row_ratio(mass, [&](std::size_t p, int a) { return bonded[3 * p + a]; }));
}

TimeStepBound time_step_bound(const std::vector<double>& bonded, const std::vector<double>& extra,
                              const std::vector<int>& extra_index,
                              const std::vector<double>& mass) {
  return bound_of(largest_row_ratio(mass, [&](std::size_t p, int a) {
    return bonded[3 * p + a] + extra_row(extra, extra_index, p, a);
  }));
}

RowRatio largest_extra_row_ratio(const std::vector<double>& extra,
                                 const std::vector<int>& extra_index,
                                 const std::vector<double>& mass) {
  if (extra.empty()) return {};
  return largest_row_ratio(
      mass, [&](std::size_t p, int a) { return extra_row(extra, extra_index, p, a); });
}

double damping_rate_bound(const Lattice& L, const std::vector<double>& dashpot) {
  if (dashpot.empty()) return 0.0;
  const auto& B = L.bonds;
  std::vector<double> rows(3 * L.particle_count(), 0.0);
  for (std::size_t b = 0; b < B.i.size(); ++b)
    add_axial_rows(B, b, dashpot[b], rows.data());
  double gamma = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
    gamma = std::max(gamma, rows[r] / L.particles.mass[r / 3]);
  return gamma;
}

double damped_time_step(const TimeStepBound& bound, double gamma_max) {
  if (!(gamma_max > 0)) return bound.dt_critical;
  const double w = bound.omega_max, g = 0.5 * gamma_max;
  return 2.0 / (g + std::sqrt(g * g + w * w));
}

} // namespace sb::lattice
