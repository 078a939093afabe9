#include "continuum/omega_max.hpp"

#include "workbench/base/lanczos.hpp"

namespace sb::continuum {

namespace {

// The Lanczos policy (workbench/base/lanczos.hpp) on this rank's entries of distributed vectors;
// the dots are summed over the ranks by deal.II.
struct DistributedOps {
  const std::function<void(const DistributedVector&, DistributedVector&)>& K;
  const DistributedVector& mass;
  const DistributedVector& inv_mass;
  DistributedVector scratch;

  void stiffness(const DistributedVector& x, DistributedVector& y) { K(x, y); }
  double mass_dot(const DistributedVector& x, const DistributedVector& y) {
    scratch = x;
    scratch.scale(mass);
    return scratch * y;
  }
  double dot(const DistributedVector& x, const DistributedVector& y) { return x * y; }
  void scale_by_inverse_mass(DistributedVector& x) { x.scale(inv_mass); }
  void add(DistributedVector& y, double a, const DistributedVector& x) { y.add(a, x); }
  void scale(DistributedVector& x, double a) { x *= a; }
};

} // namespace

double lanczos_lambda_max(
    const std::function<void(const DistributedVector&, DistributedVector&)>& stiffness,
    const DistributedVector& mass, const DistributedVector& inv_mass,
    const DistributedVector& start, unsigned int steps) {
  DistributedOps ops{stiffness, mass, inv_mass, start};
  return sb::lanczos_lambda_max(ops, start, steps);
}

} // namespace sb::continuum
