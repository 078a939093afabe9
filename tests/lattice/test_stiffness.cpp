// The stiffness of the two shear forms (issue 3): K assembled column by column from the force
// routine itself (f = -K u is linear, so K e_j = -f(e_j) exactly) on the 6 mm cube of 1 mm gmsh
// tets. `conservative`: symmetric by construction, positive definite (apart from the six rigid
// modes) at nu = 0.36, indefinite at nu = 0.45. `paper`: not symmetric.
#include "lattice/elastic_operator.hpp"
#include "lattice/stable_time_step.hpp"
#include "lattice_test_support.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sb::lattice {
namespace {

struct Spectrum {
  double asymmetry = 0;  // |K - K^T| / |K| (Frobenius)
  double lambda_7 = 0;   // 7th smallest eigenvalue of sym(K) / largest (first 6: rigid modes)
  double lambda_min = 0; // smallest / largest
};

Spectrum spectrum(double nu, ShearForm form) {
  const Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, nu, 2680);
  const Eigen::MatrixXd K = test::assembled_stiffness(L, form);
  Spectrum s;
  s.asymmetry = (K - K.transpose()).norm() / K.norm();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()),
                                                     Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& e = eig.eigenvalues();
  const double top = e(e.size() - 1);
  s.lambda_7 = e(6) / top;
  s.lambda_min = e(0) / top;
  std::printf("[stiffness %s nu=%.2f] %zu particles: asymmetry %.2e, lambda_min/lambda_max "
              "%+.3e, lambda_7/lambda_max %+.3e\n",
              shear_form_name(form), nu, L.particle_count(), s.asymmetry, s.lambda_min, s.lambda_7);
  return s;
}

TEST(Stiffness, ConservativeFormIsSymmetricAndDefiniteUntilNuNearPointFour) {
  const Spectrum a = spectrum(0.36, ShearForm::conservative);
  EXPECT_LT(a.asymmetry, 1e-12); // symmetric up to round-off
  // Six rigid modes (three translations, three infinitesimal rotations) have zero energy in the
  // small-displacement kinematics; everything else is positive.
  EXPECT_LT(std::abs(a.lambda_min), 1e-10);
  EXPECT_GT(a.lambda_7, 1e-6);
  const Spectrum b = spectrum(0.40, ShearForm::conservative); // reported: the edge
  EXPECT_LT(b.asymmetry, 1e-12);
  const Spectrum c = spectrum(0.45, ShearForm::conservative);
  EXPECT_LT(c.lambda_min, -1e-4); // a negative-stiffness mode
}

TEST(Stiffness, PaperFormIsNotSymmetric) {
  const Spectrum a = spectrum(0.2, ShearForm::paper);
  EXPECT_GT(a.asymmetry, 1e-3);
  spectrum(0.40, ShearForm::paper); // reported
}

} // namespace
} // namespace sb::lattice

namespace sb::lattice {
namespace {

// The time step bound (stable_time_step.hpp) is an upper bound of the true highest frequency:
// omega_max^2 = largest eigenvalue of M^-1/2 K M^-1/2, from the assembled K.
TEST(TimeStepBound, BoundsTheHighestFrequency) {
  for (double nu : {0.2, 0.31}) {
    const Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, nu, 2680);
    const double omega = test::dense_omega_max(L);
    const auto bound =
        time_step_bound(bonded_stiffness_bound(L, ShearForm::conservative, {}), L.particles.mass);
    std::printf("[time step nu=%.2f] omega_max %.4g rad/s, Gershgorin bound %.4g rad/s (x%.2f)\n",
                nu, omega, bound.omega_max, bound.omega_max / omega);
    EXPECT_GE(bound.omega_max, omega);
    EXPECT_LT(bound.omega_max, 4 * omega); // and not uselessly pessimistic
  }
}

} // namespace
} // namespace sb::lattice
