// The coupling's verification problem (shipped with the code, as Laghos ships its own): a bar
// along z in uniaxial strain, one displacement component. The lattice is the lattice's 1D limit,
// a chain of particles at spacing a (springs k = M A / a, masses rho A a, M the constrained
// modulus); the continuum is linear elements of size h with lumped masses; they overlap on
// [z_begin, z_end] and are coupled there by the bridging-domain method (bridging_domain.hpp).
// Energies are weighted per bond and per element by the weight at its midpoint, masses by the
// weights of the half-bonds / half-elements they lump. Both sides step together (one dt).
#pragma once

#include "coupling/bridging_domain.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace sb::coupling {

struct CoupledBarSpec {
  double spacing = 1.0;   // a, m: lattice particle spacing
  double mesh_size = 2.0; // h, m: continuum element size (a multiple of a)
  double z_begin = 100.0; // m: overlap start (on both grids); the lattice is [0, z_end]
  double z_end = 110.0;   // m: overlap end (on both grids); the continuum is [z_begin, length]
  double length = 300.0;  // m
  double modulus = 1.0;   // M, Pa
  double density = 1.0;   // kg/m^3
  double area = 1.0;      // m^2
  double dt_safety = 0.5; // dt = safety x a / c
};

class CoupledBar {
public:
  /// Throws std::invalid_argument when the overlap's ends are not on both grids.
  explicit CoupledBar(const CoupledBarSpec& spec);

  /// Sets u and the half-step velocity v(t = -dt/2) of both sides from u0(z), v0(z); the
  /// continuum's values in the overlap are the lattice's (interpolated), so the constraint holds.
  void set_initial(const std::function<double(double)>& u0,
                   const std::function<double(double)>& v0);
  /// External forces on the lattice's first particle and the continuum's last node, N.
  void set_end_forces(double lattice_end, double continuum_end);
  /// One central-difference step: forces, trial velocities, the constraint's projection, u += dt v.
  void step();

  /// The conserved energy of the leapfrog scheme: 1/2 v M v + 1/2 u(n) K u(n+1), J.
  double energy() const;
  /// The same energy over the part of the lattice left of z (its particles and the bonds between
  /// them, with their weights): what a wave left behind there.
  double lattice_energy_left_of(double z) const;
  /// The continuum element stress at z, Pa (tension > 0).
  double continuum_stress(double z) const;
  /// max |constraint| on the velocities, m/s.
  double velocity_mismatch() const { return constraint_->mismatch(vL_, vC_); }

  double dt() const { return dt_; }
  double time() const { return time_; }
  double wave_speed() const { return c_; }
  const std::vector<double>& lattice_positions() const { return xL_; }
  const std::vector<double>& lattice_velocity() const { return vL_; }
  double bond_stiffness() const { return k_bond_; }
  double particle_mass() const { return m_particle_; }

private:
  void forces(const std::vector<double>& uL, const std::vector<double>& uC, std::vector<double>& fL,
              std::vector<double>& fC) const;
  double stored(const std::vector<double>& uL0, const std::vector<double>& uL1,
                const std::vector<double>& uC0, const std::vector<double>& uC1) const;

  CoupledBarSpec spec_;
  OverlapWeight weight_;
  double c_ = 0, dt_ = 0, time_ = 0, k_bond_ = 0, k_element_ = 0, m_particle_ = 0;
  std::vector<double> xL_, xC_;           // positions
  std::vector<double> wBond_, wElement_;  // energy weights (lattice's beta, continuum's alpha)
  std::vector<double> mL_, mC_;           // weighted lumped masses
  std::vector<double> uL_, uC_, vL_, vC_; // u(n), v(n - 1/2)
  std::vector<double> uL_prev_, uC_prev_; // u(n - 1), for the energy
  double f_lattice_end_ = 0, f_continuum_end_ = 0;
  std::optional<BridgingConstraint> constraint_;
};

} // namespace sb::coupling
