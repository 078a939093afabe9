#include "lattice/lattice_frequency.hpp"

#include "lattice/elastic_operator.hpp"
#include "workbench/base/lanczos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace sb::lattice {

namespace {

// The Lanczos policy on the lattice's 3N-vectors; K through the time loop's own elastic pipeline
// (ElasticOperator gives f = -K u).
struct LatticeOps {
  ElasticOperator& K;
  const std::vector<double>& mass;

  void stiffness(const std::vector<double>& x, std::vector<double>& y) {
    K.apply(x.data(), y.data());
    for (double& v : y)
      v = -v;
  }
  double mass_dot(const std::vector<double>& x, const std::vector<double>& y) const {
    double s = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
      s += x[k] * mass[k / 3] * y[k];
    return s;
  }
  double dot(const std::vector<double>& x, const std::vector<double>& y) const {
    double s = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
      s += x[k] * y[k];
    return s;
  }
  void scale_by_inverse_mass(std::vector<double>& x) const {
    for (std::size_t k = 0; k < x.size(); ++k)
      x[k] /= mass[k / 3];
  }
  static void add(std::vector<double>& y, double a, const std::vector<double>& x) {
    for (std::size_t k = 0; k < y.size(); ++k)
      y[k] += a * x[k];
  }
  static void scale(std::vector<double>& x, double a) {
    for (double& v : x)
      v *= a;
  }
};

// A start vector with a component along every mode: splitmix64 values in [-1, 1), the same on
// every platform (std::*_distribution are not specified bit for bit).
std::vector<double> start_vector(std::size_t n) {
  std::vector<double> x(n);
  std::uint64_t s = 0x9e3779b97f4a7c15ull;
  for (double& v : x) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    v = 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }
  return x;
}

} // namespace

double measured_omega_max(Lattice& lattice, ShearForm form,
                          const std::vector<double>& tangent_factor, int threads,
                          unsigned int steps) {
  if (form == ShearForm::paper)
    throw std::logic_error("measured_omega_max: the paper shear form's stiffness is not symmetric");
  const bool scaled =
      std::any_of(tangent_factor.begin(), tangent_factor.end(), [](double t) { return t != 1.0; });
  std::vector<BondScalar> kn; // the springs at their largest tangent, for the measurement only
  if (scaled) {
    kn = lattice.bonds.kn;
    for (std::size_t b = 0; b < lattice.bond_count(); ++b)
      lattice.bonds.kn[b] *= tangent_factor[lattice.bonds.body[b]];
  }
  double lambda = 0;
  {
    ElasticOperator K(lattice, form, threads);
    LatticeOps ops{K, lattice.particles.mass};
    lambda = lanczos_lambda_max(ops, start_vector(3 * lattice.particle_count()), steps);
  }
  if (scaled) lattice.bonds.kn = std::move(kn);
  return std::sqrt(std::max(lambda, 0.0));
}

TimeStepBound measured_time_step_bound(double omega_bonded, const std::vector<double>& extra,
                                       const std::vector<int>& extra_index,
                                       const std::vector<double>& mass) {
  const RowRatio contact = largest_extra_row_ratio(extra, extra_index, mass);
  TimeStepBound b;
  b.omega_max = std::sqrt(omega_bonded * omega_bonded + contact.value);
  b.dt_critical = b.omega_max > 0 ? 2.0 / b.omega_max : 0.0;
  b.critical_particle = contact.particle;
  return b;
}

} // namespace sb::lattice
