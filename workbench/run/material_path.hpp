// A homogeneous strain path for the material-point driver (`shockbench material`): one body's law
// driven at a constant strain rate from the reference state to a peak strain and back, the same
// path for the continuum law at one quadrature point and for a block of that body's lattice, so
// their stress-strain curves can be laid over each other.
//
//   path             displacement gradient G = e G0 (tensile positive)   path strain e
//   uniaxial_strain  G0 = -e_z (x) e_z                                   compression eps_zz = -e
//   hydrostatic      G0 = -I / 3                                         volumetric compression e
//   shear            G0 = (e_x (x) e_z + e_z (x) e_x) / 2                engineering gamma_xz = e
//
// The schedule loads 0 -> peak and unloads peak -> 0, each leg in `steps_per_leg` equal
// increments, at |de/dt| = rate (time t = path length so far / rate).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sb {

enum class StrainPathKind { uniaxial_strain, hydrostatic, shear };

/// "uniaxial_strain" | "hydrostatic" | "shear"; anything else throws InputError naming `key`.
StrainPathKind parse_strain_path(const std::string& text, const std::string& key = "--path");
std::string strain_path_name(StrainPathKind kind);

/// Unit displacement gradient G0 of the path (row-major 3x3).
std::array<double, 9> path_gradient(StrainPathKind kind);

struct StrainSchedule {
  std::vector<double> time;   // s
  std::vector<double> strain; // path strain e >= 0
};

/// Loading and unloading legs (2 steps_per_leg + 1 points, starting at e = 0, t = 0). Throws
/// InputError for peak <= 0, rate <= 0 or steps_per_leg < 1.
StrainSchedule strain_schedule(double peak, double rate, int steps_per_leg);

/// Stress in the driver's order xx yy zz yz xz xy, tension positive, Pa.
using StressVoigt = std::array<double, 6>;

/// The path's own stress measure: -sigma_zz (uniaxial strain), the pressure -tr(sigma)/3
/// (hydrostatic), sigma_xz (shear); positive along the loading leg.
double path_stress(StrainPathKind kind, const StressVoigt& s);
double pressure(const StressVoigt& s);
/// sqrt(3 J2) of the deviator (von Mises equivalent stress), Pa.
double equivalent_shear_stress(const StressVoigt& s);

/// One point of a driven curve.
struct MaterialSample {
  double time = 0, strain = 0;
  StressVoigt stress{};
  double damage = 0; // fraction of damage / yielded state, 0..1 (law's own measure)
};

/// Largest |a - b| of the path stress over the path, divided by the largest |b| (b the
/// reference curve); both curves on the same schedule (same length, else InputError).
double curve_difference(StrainPathKind kind, const std::vector<MaterialSample>& a,
                        const std::vector<MaterialSample>& b);

} // namespace sb
