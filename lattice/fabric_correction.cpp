#include "lattice/fabric_correction.hpp"

#include "lattice/elasticity_measure.hpp"

#include <array>
#include <cmath>

namespace sb::lattice {
namespace {

double p2(double x) {
  return 0.5 * (3 * x * x - 1);
}

// sum_b w_b l^2 h_b [k_n n_k^4 + k_s (n_k^2 - n_k^4)] per axis k over the bonds of `body`, w_b
// the bond's share in the region `inside` (empty: every bond, share 1), h_b = 1 or P2(n_z).
std::array<double, 3> axis_sums(const Lattice& L, int body, bool weighted,
                                const std::vector<unsigned char>& inside) {
  std::array<double, 3> M{0, 0, 0};
  const Bonds& B = L.bonds;
  for (std::size_t b = 0; b < L.bond_count(); ++b) {
    if (B.body[b] != body) continue;
    const double share = inside.empty() ? 1.0 : 0.5 * (inside[B.i[b]] + inside[B.j[b]]);
    if (share == 0) continue;
    const auto n = B.normal(b);
    const double l = B.length(b), h = weighted ? p2(n[2]) : 1.0;
    for (int k = 0; k < 3; ++k) {
      const double n2 = n[k] * n[k], n4 = n2 * n2;
      M[k] += share * l * l * h * (B.kn[b] * n4 + B.ks[b] * (n2 - n4));
    }
  }
  return M;
}

} // namespace

std::vector<FabricCorrection> correct_axial_fabric(Lattice& L) {
  std::vector<FabricCorrection> out;
  for (std::size_t body = 0; body < L.body_names.size(); ++body) {
    const int id = static_cast<int>(body);
    FabricCorrection f;
    f.body = L.body_names[body];
    std::vector<unsigned char> inside(L.particle_count(), 0);
    const std::vector<int> interior = interior_particles(L, id);
    for (int p : interior)
      inside[p] = 1;
    f.interior = interior.size() >= kFabricMinInteriorParticles;
    if (!f.interior) inside.clear();
    const std::array<double, 3> M0 = axis_sums(L, id, false, inside),
                                M1 = axis_sums(L, id, true, inside);
    const double mean0 = (M0[0] + M0[1] + M0[2]) / 3, mean1 = (M1[0] + M1[1] + M1[2]) / 3;
    if (!(mean0 > 0)) {
      f.refused = true;
      out.push_back(f);
      continue;
    }
    for (int k = 0; k < 3; ++k)
      f.M_before[k] = f.M_after[k] = M0[k] / mean0;
    // M_z(a) = (M_x(a) + M_y(a)) / 2, with M_k(a) = M0_k + a M1_k.
    const double a = (0.5 * (M0[0] + M0[1]) - M0[2]) / (M1[2] - 0.5 * (M1[0] + M1[1]));
    f.a_fit = a;
    if (!(std::abs(a) < kFabricMaxA)) {
      f.refused = true;
      out.push_back(f);
      continue;
    }
    f.a = a;
    f.c = mean0 / (mean0 + a * mean1);
    for (int k = 0; k < 3; ++k)
      f.M_after[k] = f.c * (M0[k] + a * M1[k]) / mean0;
    for (std::size_t b = 0; b < L.bond_count(); ++b) {
      if (L.bonds.body[b] != id) continue;
      const double g = f.c * (1 + a * p2(L.bonds.normal(b)[2]));
      L.bonds.kn[b] *= g;
      L.bonds.ks[b] *= g;
    }
    out.push_back(f);
  }
  return out;
}

} // namespace sb::lattice
