// Parameters of the bond laws of one body, resolved from its material card: the seed's raw
// lattice parameters where the card gives them, else strengths mapped to ultimate deformations
// u* = sigma d / E (d = mean bond length; DESIGN.md "Material cards"), else "never".
#pragma once

#include "lattice/spring_response.hpp"
#include "workbench/input/dlsm_card_keys.hpp"
#include "workbench/input/lattice_settings.hpp"
#include "workbench/input/parameters.hpp"
#include "workbench/input/scene.hpp"

#include "workbench/physics/hugoniot_stiffening.hpp"

#include <limits>
#include <memory>
#include <string>

namespace sb::lattice {

struct LawParameters {
  static constexpr double never = std::numeric_limits<double>::infinity();
  double un_star = never;  // Eq. 2: tensile break at delta >= un*, m
  double us_star = never;  // Eq. 4: shear break at |s| >= us*, m
  double uc1 = never;      // Eq. 10: first hydro-compressive yield (compression magnitude), m
  double uc2 = never;      // Eq. 10: second yield, m
  double beta_c1 = 0.0;    // Eq. 10: stiffness factor after the first yield
  double beta_c2 = 0.0;    // Eq. 10: stiffness factor after the second yield
  double lambda_dp = 1.0;  // Eq. 19: 1 pure damage, 0 pure plastic
  double v_ref = never;    // Eq. 21-22: reference deformation rate, m/s
  double rate_alpha = 0.0; // Eq. 21-22: rate coefficient alpha
  // Hugoniot stiffening of the hydro springs (lattice.hugoniot_stress; none: the seed's law).
  std::shared_ptr<const HugoniotStiffening> stiffening;
  // lattice.thresholds = "strain": 1 / l_ref (law_reference_length), so that a bond of length l
  // carries every deformation above (u*, u_c, v_ref) times l / l_ref; 0: "displacement".
  double threshold_per_length = 0.0;
};

/// The factor on a bond's deformation thresholds (lattice.thresholds): l / l_ref, or exactly 1
/// for the seed's displacements (so that those runs are bit for bit what they were).
[[gnu::always_inline]] inline double threshold_scale(const LawParameters& p, double length) {
  return p.threshold_per_length > 0 ? length * p.threshold_per_length : 1.0;
}

/// The factor on a bond's normal thresholds (u_c1, u_c2, u_n*, v_ref): the threshold_scale
/// `scale` times the bond's normal_factor (lattice.thresholds = "equalized", else exactly 1).
[[gnu::always_inline]] inline double normal_threshold_scale(double scale,
                                                            const BondDeformation& d) {
  return scale * d.normal_factor;
}

/// Eq. 2 and 4: the bond breaks when its normal deformation reaches u_n* (tension) or its shear
/// deformation |s| reaches u_s*, both times the bond's threshold_scale `scale`, u_n* also times
/// its normal_factor (threshold_equalization.hpp).
[[gnu::always_inline]] inline bool bond_breaks(const LawParameters& p, const BondDeformation& d,
                                               double scale) {
  const double us = p.us_star * scale;
  return d.delta >= p.un_star * normal_threshold_scale(scale, d) || d.shear2 >= us * us;
}
[[gnu::always_inline]] inline bool bond_breaks(const LawParameters& p, const BondDeformation& d) {
  return bond_breaks(p, d, threshold_scale(p, d.length));
}

/// Where a law's card parameter comes from, for its messages: "bodies.B (card F): lattice law
/// 'L' needs lattice.KEY".
std::string law_needs(const Body& body, const char* law, const char* key);

/// Eq. 2 and 4 from the card: u_n*, u_s* raw where the card gives them, else from the tensile
/// and shear strengths as u* = sigma d / E (d the mean bond length), else never. What every law
/// that breaks reads (brittle, hydro, hydro_rate).
LawParameters break_parameters(const Body& body, double mean_bond_length);

/// The length the card's deformations refer to (the d of u* = sigma d / E, and the l_ref of
/// threshold_scale): with the seed's displacement thresholds the lattice's own mean bond length;
/// with strain thresholds continuum.bond_length, the length the continuum's rock laws divide the
/// same card deformations by, so that every bond of the lattice yields at the bundle's strain
/// whatever lattice (scene, driver block, coupled region) the laws are resolved for.
double law_reference_length(const Scene& scene, double lattice_mean_bond_length);

/// The laws a body may name in lattice_law (the registry, law_registry.hpp).
bool is_known_law(const std::string& law);
std::string known_laws(); // "elastic, brittle, hydro, hydro_rate"

/// Resolves the parameters `law` needs for `body` by the law's own from_card(). Throws
/// InputError (naming the body, the card and the missing key) when the law needs a parameter the
/// card gives neither raw nor as a strength (hydro: uc1 or strength.compressive; hydro_rate: also
/// v_ref and alpha), or for an unknown law. mean_bond_length is law_reference_length's; with
/// `strain` thresholds every deformation threshold of a bond scales with its length over it
/// (threshold_scale).
LawParameters resolve_law_parameters(const Body& body, const std::string& law,
                                     double mean_bond_length,
                                     ThresholdMode thresholds = ThresholdMode::displacement);

} // namespace sb::lattice
