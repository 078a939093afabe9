#include "lattice/energy_weights.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sb::lattice {

std::vector<double> apply_energy_weights(Lattice& L,
                                         const std::function<double(const Vec3&)>& weight) {
  const auto& X = L.particles.position;
  auto& B = L.bonds;
  const std::size_t n = L.particle_count();
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  std::vector<double> bond_weight(L.bond_count());
  for (std::size_t b = 0; b < L.bond_count(); ++b) {
    const std::size_t i = static_cast<std::size_t>(B.i[b]), j = static_cast<std::size_t>(B.j[b]);
    const Vec3 mid{0.5 * (X[3 * i] + X[3 * j]), 0.5 * (X[3 * i + 1] + X[3 * j + 1]),
                   0.5 * (X[3 * i + 2] + X[3 * j + 2])};
    const double w = weight(mid);
    if (!(w >= 0.0 && w <= 1.0))
      throw std::invalid_argument("apply_energy_weights: weight " + std::to_string(w) +
                                  " outside [0, 1] at bond " + std::to_string(b));
    bond_weight[b] = w;
    B.kn[b] *= w;
    B.ks[b] *= w;
    sum[i] += w;
    sum[j] += w;
    ++count[i];
    ++count[j];
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (!(sum[p] > 0.0))
      throw std::invalid_argument("apply_energy_weights: particle " + std::to_string(p) +
                                  " has no bond of positive weight");
    L.particles.mass[p] *= sum[p] / count[p];
  }
  return bond_weight;
}

} // namespace sb::lattice
