// The lattice's case keys ([lattice]), typed: declared once with their type, dimension, default
// and doc string (declare) and read once from a checked table (parse), as deal.II's classes do
// with declare_parameters / parse_parameters. The lattice reads these values, never the strings.
#pragma once

#include "workbench/input/named_enum.hpp"

#include <string>
#include <vector>

namespace sb {

class Schema;
class ParameterTable;

/// The multi-body shear force form (lattice.shear; force_gather.hpp). `none`: normal springs only,
/// the classic lattice spring model, whose Poisson ratio is 1/4 whatever the card says.
enum class ShearForm { conservative, paper, none };
template <> struct EnumNames<ShearForm> {
  static constexpr NamedValue<ShearForm> values[] = {{"conservative", ShearForm::conservative},
                                                     {"paper", ShearForm::paper},
                                                     {"none", ShearForm::none}};
};

/// The lattice coefficient alpha3D (lattice.alpha; lattice_build.hpp). `relaxed` and `matched`
/// build like `local`; `relaxed` is then stiffened by the measured non-affine relaxation, `matched`
/// scales k_n and k_s so that the relaxed M and G are the card's (relaxed_calibration.hpp).
enum class AlphaMode { local, global, relaxed, matched };
template <> struct EnumNames<AlphaMode> {
  static constexpr NamedValue<AlphaMode> values[] = {{"local", AlphaMode::local},
                                                     {"global", AlphaMode::global},
                                                     {"relaxed", AlphaMode::relaxed},
                                                     {"matched", AlphaMode::matched}};
};

/// What a bond's yield and break deformations refer to (lattice.thresholds; law_parameters.hpp).
/// `displacement`: the seed's, every bond of a body yields and breaks at the card's u* whatever its
/// length; `strain`: a bond of length l at u* l / l_ref, l_ref = continuum.bond_length, so every
/// bond at the strain u* / l_ref that the continuum's spring bundle has (law_reference_length);
/// `equalized`: strain's, and the normal thresholds of each bond times its own strain ratio in a
/// relaxed hydrostatic strain, so that every bond yields at the card's applied strain along that
/// path (lattice/threshold_equalization.hpp).
enum class ThresholdMode { displacement, strain, equalized };
template <> struct EnumNames<ThresholdMode> {
  static constexpr NamedValue<ThresholdMode> values[] = {
      {"displacement", ThresholdMode::displacement},
      {"strain", ThresholdMode::strain},
      {"equalized", ThresholdMode::equalized}};
};
/// True when the thresholds are strains of continuum.bond_length (every mode but the seed's).
inline bool strain_thresholds(ThresholdMode m) {
  return m != ThresholdMode::displacement;
}

/// Direction dependence of the springs (lattice.fabric; lattice/fabric_correction.hpp).
/// `as_built`: Eq. 5-6 for every bond whatever its direction; `axial`: each body's springs times
/// c (1 + a P2(n_z)) so that its affine uniaxial-strain modulus along z is its in-plane one.
enum class FabricMode { as_built, axial };
template <> struct EnumNames<FabricMode> {
  static constexpr NamedValue<FabricMode> values[] = {{"as_built", FabricMode::as_built},
                                                      {"axial", FabricMode::axial}};
};

/// How the time step's omega_max is found (lattice.time_step; lattice/lattice_frequency.hpp).
/// `bound`: the Gershgorin row sums of M^-1 K (stable_time_step.hpp), an upper bound that needs no
/// iteration; `measured`: Lanczos on the bonded stiffness plus the contact rows' diagonal bound.
enum class TimeStepMode { bound, measured };
template <> struct EnumNames<TimeStepMode> {
  static constexpr NamedValue<TimeStepMode> values[] = {{"bound", TimeStepMode::bound},
                                                        {"measured", TimeStepMode::measured}};
};

/// The numerical stress gauge (lattice.gauge; bond_gauge.hpp).
enum class GaugeKind { slab, plane, virial };
template <> struct EnumNames<GaugeKind> {
  static constexpr NamedValue<GaugeKind> values[] = {
      {"slab", GaugeKind::slab}, {"plane", GaugeKind::plane}, {"virial", GaugeKind::virial}};
};

/// Which force of a cut bond the gauge sums (lattice.gauge_force; bond_gauge.hpp): `spring`, the
/// bond's own f_n n + f_s (the seed's Eq. 8), or `pair`, the force the two particles exchange in
/// the equations of motion (with the conservative shear f_n n + H_i g_ij - H_j g_ji).
enum class GaugeForce { spring, pair };
template <> struct EnumNames<GaugeForce> {
  static constexpr NamedValue<GaugeForce> values[] = {{"spring", GaugeForce::spring},
                                                      {"pair", GaugeForce::pair}};
};

struct LatticeSettings {
  double particle_size = 1e-3; // m
  AlphaMode alpha_mode = AlphaMode::relaxed;
  ShearForm shear_form = ShearForm::conservative;
  GaugeKind gauge_kind = GaugeKind::slab;
  GaugeForce gauge_force = GaugeForce::spring;
  ThresholdMode thresholds = ThresholdMode::displacement;
  FabricMode fabric = FabricMode::as_built;
  double dt_safety = 0.5;
  TimeStepMode time_step = TimeStepMode::bound;
  double porosity = 0.0;
  long seed = 1;        // porosity's random draws
  long realization = 1; // which lattice of this size (mesh_realization.hpp); 0 = gmsh's mesh
  std::vector<std::string> porous_bodies; // empty: every body but the flyer
  double damping = 0.0;                   // 1/s, mass-proportional; 0 = none
  double bond_viscosity = 0.0;            // damping ratio of the bond dashpots; 0 = none
  double contact_stiffness_factor = 2.0;  // x K_p (surface_contact.hpp)

  /// Declares every lattice.* key of a case.
  static void declare(Schema& schema);
  /// The values of a table checked against a schema with declare()'s keys; `bodies` are the
  /// case's body names (lattice.porous_bodies must name them). Throws InputError.
  static LatticeSettings parse(const ParameterTable& table, const std::vector<std::string>& bodies);
};

/// Mean bond length of a lattice of particle size d, over d: the tet edges of gmsh's Delaunay
/// meshes (measured 1.26 - 1.31 d on the shipped geometries at d = 1 mm, 1.32 d at 0.5 mm; `check`
/// prints the scene's own).
constexpr double kMeanBondLengthPerParticleSize = 1.28;
/// The mean bond length of a lattice of particle size d (continuum.bond_length's default).
inline double mean_bond_length(double particle_size) {
  return kMeanBondLengthPerParticleSize * particle_size;
}

} // namespace sb
