// alpha_mode = "relaxed": Eq. 5-6 with the local alpha give the card's moduli for an affine
// (homogeneous) deformation of the lattice, but a random tet lattice under load also deforms
// non-affinely, and that relaxation lowers its true (long-wavelength) stiffness: about 9 % for the
// uniaxial-strain modulus M on gmsh lattices (so about 4.5 % on wave speed and impedance).
// This mode measures the relaxation once per Poisson ratio on a calibration cube of the same
// mesher and particle size (side 10 d, surface particles held at the affine displacement,
// interior relaxed by conjugate gradients), kappa_M = U_relaxed / U_affine for uniaxial strain
// (mean of x, y, z), and stiffens every spring of that material by 1 / kappa_M (E' = E / kappa_M,
// nu kept), so the lattice's relaxed M is the card's.
#pragma once

#include "lattice/lattice.hpp"
#include "workbench/geometry/mesh.hpp"

#include <array>

#include <filesystem>

namespace sb::lattice {

struct RelaxationCalibration {
  double kappa_M = 1.0; // relaxed / affine uniaxial-strain energy of the cube
  double spread = 0.0;  // max - min of kappa over the three directions
  std::size_t particles = 0;
  int cg_iterations = 0; // total over the three solves
};

/// Side of the relaxed mode's calibration cube, in d.
constexpr double kRelaxCubeCells = 10;

/// The calibration cube (side `cells` x d) meshed like the scenes (Delaunay tets of size d),
/// through the workbench's generate_mesh; its .geo is written into cache_dir (or the system's
/// temporary folder when cache_dir is empty). `realization` as in generate_mesh.
Mesh calibration_cube_mesh(double d, const std::filesystem::path& cache_dir, double cells = 10,
                           long realization = 0);

/// kappa_M of a lattice of the cube with Poisson ratio nu (independent of E and density).
RelaxationCalibration measure_relaxation(const Mesh& cube, double nu, int threads = 1);

/// A cube lattice's moduli by energy against the card's (E, nu): M along x, y, z (uniaxial
/// strain e, U / (1/2 M e^2 V)) and G in the planes xy, yz, zx (simple shear g, U / (1/2 G g^2 V)),
/// for the affine field and relaxed with the surface held (V from the particles' bounding box).
struct CubeModuli {
  std::array<double, 3> M_affine{}, M_relaxed{}, G_affine{}, G_relaxed{};
  static double mean(const std::array<double, 3>& v) { return (v[0] + v[1] + v[2]) / 3; }
  double M_affine_mean() const { return mean(M_affine); }
  double M_relaxed_mean() const { return mean(M_relaxed); }
  double G_affine_mean() const { return mean(G_affine); }
  double G_relaxed_mean() const { return mean(G_relaxed); }
};
CubeModuli measure_cube_moduli(const Lattice& cube, double E, double nu, int threads = 1);

/// Isotropy checks of a cube lattice by energy against the card's (E, nu), affine and relaxed as
/// above: K from a hydrostatic strain e (U / (9/2 K e^2 V)) and M along the cube's diagonal
/// (1, 1, 1) / sqrt 3. An isotropic lattice has K = M - 4/3 G and the axes' M along the diagonal;
/// a cubic one M_111 = K + 4/3 G (README "The lattice is not isotropic").
struct CubeIsotropy {
  double K_affine = 0, K_relaxed = 0, M_diagonal_affine = 0, M_diagonal_relaxed = 0;
};
CubeIsotropy measure_cube_isotropy(const Lattice& cube, double E, double nu, int threads = 1);

// alpha_mode = "matched": `relaxed` keeps the affine error of Eq. 5-6 (the relaxation is taken
// relative to the lattice's own affine energy, not the card's) and moves M and G together with
// one factor (bench/lattice_calibration_cube: after it the cube's M_zz is +3.2 % (nu 0.2) /
// +5.8 % (nu 0.33) and G -1.3 / -7.4 %). This mode scales k_n and k_s by separate factors so
// that the cube's relaxed energies are the card's: U_M = 1/2 M e^2 V for uniaxial strain (the
// mean over x, y, z) and U_G = 1/2 G g^2 V for simple shear (the mean over the three planes).
// The relaxed energy U(f_n, f_s) = min over the free particles of f_n U_n + f_s U_s (U_n, U_s the
// normal and shear springs' energies of a field at unit factors) is homogeneous of degree 1 and
// its gradient is (U_n, U_s) at the minimiser (envelope theorem), so each Newton step solves
// the 2 x 2 system of those energies; 1-2 steps reach 1e-4. At nu = 1/4 (k_s = 0) only M can be
// matched (f_s = 1), and G follows.
// The cube is 16 d on a side, not the relaxed mode's 10 d: its held surface stiffens the relaxed
// moduli by O(1 / side), which a match carries into the bulk as a soft lattice. Factors matched on
// a cube of realization 1 and measured on a 24 d cube of realization 2: 10 d cube M -1.8 % (nu
// 0.2) / -3.2 % (nu 0.33), G +0.2 / +2.3 %; 16 d cube M -0.5 / -1.0 %, G +0.4 / +1.5 %; the
// relaxed mode's kappa_M of the 10 d cube there: M -0.6 / -0.1 %, G -1.1 / -5.3 %.
constexpr double kMatchCubeCells = 16;

struct ModulusMatch {
  double kn_factor = 1.0, ks_factor = 1.0;
  double M_error = 0, G_error = 0; // relaxed cube against the card after the match
  int newton_steps = 0;
  std::size_t particles = 0;
};

/// The two factors for a lattice of the cube with Poisson ratio nu. Throws RunError when the
/// match does not converge or a factor leaves (0.5, 2) (the springs would be far from Eq. 5-6).
ModulusMatch match_card_moduli(const Mesh& cube, double nu, int threads = 1);
/// The same on the kMatchCubeCells cube of particle size d and that realization of the mesher.
ModulusMatch match_card_moduli(double d, const std::filesystem::path& cache_dir, long realization,
                               double nu, int threads = 1);

} // namespace sb::lattice
