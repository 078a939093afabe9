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

#include "workbench/geometry/mesh.hpp"

#include <filesystem>

namespace sb::lattice {

struct RelaxationCalibration {
  double kappa_M = 1.0; // relaxed / affine uniaxial-strain energy of the cube
  double spread = 0.0;  // max - min of kappa over the three directions
  std::size_t particles = 0;
  int cg_iterations = 0; // total over the three solves
};

/// The calibration cube (side `cells` x d) meshed like the scenes (Delaunay tets of size d),
/// through the workbench's generate_mesh; its .geo is written into cache_dir (or the system's
/// temporary folder when cache_dir is empty). `realization` as in generate_mesh.
Mesh calibration_cube_mesh(double d, const std::filesystem::path& cache_dir, double cells = 10,
                           long realization = 0);

/// kappa_M of a lattice of the cube with Poisson ratio nu (independent of E and density).
RelaxationCalibration measure_relaxation(const Mesh& cube, double nu, int threads = 1);

} // namespace sb::lattice
