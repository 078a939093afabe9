#include "workbench/physics/hugoniot_stiffening.hpp"

#include "workbench/base/error.hpp"
#include "workbench/physics/hydro_compressive.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace sb {
namespace {

constexpr std::size_t kIntervals = 2048; // table of G over [onset, end]: linear interpolation
constexpr double kRampWidth = 0.1;       // G's ramp at eta_x spans 10 % of eta_x

double pow5(double x) {
  const double x2 = x * x;
  return x2 * x2 * x;
}

/// Bounds m1 = sqrt(c1 / eta), m2 = sqrt(c2 / eta) (clamped to 1) of the envelope's three pieces
/// in mu = n_z: a spring along mu is compressed by eta mu^2.
struct PieceBounds {
  double m1, m2;
  PieceBounds(const TriLinearStrains& t, double eta)
      : m1(std::min(1.0, std::sqrt(t.c1 / eta))), m2(std::min(1.0, std::sqrt(t.c2 / eta))) {}
};

} // namespace

HugoniotStiffening::HugoniotStiffening(const LinearHugoniot& hugoniot, BundleConstants bundle,
                                       TriLinearStrains tri, double max_stress, const char* where)
    : hugoniot_(hugoniot), bundle_(bundle), tri_(tri) {
  if (!(hugoniot.rho0 > 0) || !(hugoniot.C0 > 0) || !(hugoniot.s >= 0) || !(bundle.A > 0))
    throw InputError(fmt::format("{}: lattice.hugoniot_stress needs density > 0, eos.C0 > 0, "
                                 "eos.s >= 0 and a stable elastic set (got density {} kg/m^3, "
                                 "eos.C0 = {} m/s, eos.s = {}, spring constant A = {:.4g} GPa)",
                                 where, hugoniot.rho0, hugoniot.C0, hugoniot.s, bundle.A * 1e-9));
  if (!(tri.c1 > 0) || !(tri.c2 > tri.c1) || tri.b1 < 0 || tri.b2 < 0)
    throw InputError(fmt::format("{}: lattice.hugoniot_stress needs yield strains 0 < uc1 < uc2 "
                                 "and lattice.beta_c1, lattice.beta_c2 >= 0 (the calibration "
                                 "takes no softening envelope; got uc1 = {:.4g}, uc2 = {:.4g} "
                                 "of the bond length, beta_c1 = {}, beta_c2 = {})",
                                 where, tri.c1, tri.c2, tri.b1, tri.b2));
  end_ = hugoniot.compression_at_stress(max_stress);
  if (!(max_stress > 0) || !(end_ < hugoniot.max_compression()))
    throw InputError(
        fmt::format("{}: lattice.hugoniot_stress = {:.4g} GPa: expected a stress "
                    "> 0 within the Hugoniot's range (s eta < 0.9: below {:.4g} GPa)",
                    where, max_stress * 1e-9,
                    hugoniot.stress_at_compression(hugoniot.max_compression()) * 1e-9));
  // eta_x: the first compression where the Hugoniot rises above the springs' own curve.
  const int scan = 4000;
  double lo = 0, hi = -1;
  for (int i = 1; i <= scan && hi < 0; ++i) {
    const double eta = end_ * i / scan;
    if (excess(eta) > 0)
      hi = eta;
    else
      lo = eta;
  }
  if (hi < 0)
    throw InputError(fmt::format("{}: lattice.hugoniot_stress = {:.4g} GPa: the card's Hugoniot "
                                 "stays below the hydro springs' own uniaxial curve up to that "
                                 "stress ({:.4g} GPa there): nothing to stiffen",
                                 where, max_stress * 1e-9, springs_uniaxial_stress(end_) * 1e-9));
  if (lo > 0)
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (excess(mid) > 0 ? hi : lo) = mid;
    }
  // G steps up at eta_x (by 2 eta_x X'(eta_x) / A); a linear ramp centred there, of width w,
  // moves the force it misses just above eta_x to just below it, so T (which integrates G) is
  // exact again beyond the ramp to O(w^2 G'), and no particle has to settle on a step.
  crossing_ = lo > 0 ? hi : 0.0;
  // Where B < 0 the springs' curve drops at c1 (the negative shear springs switch off): an
  // excess that starts below it would have to follow that drop, which G (a force of the
  // compression alone) cannot.
  if (bundle_.B < 0 && crossing_ < tri_.c1 / (1.0 - 0.5 * kRampWidth))
    throw InputError(fmt::format("{}: lattice.hugoniot_stress: the card's Hugoniot overtakes the "
                                 "springs at {:.3g} %, before their first yield at {:.3g} % "
                                 "(after it their negative shear springs switch off): no "
                                 "stiffening follows it there",
                                 where, 100 * crossing_, 100 * tri_.c1));
  const double w = kRampWidth * crossing_, foot = crossing_ - 0.5 * w;
  const double ramp_end = crossing_ + 0.5 * w, ramp_top = closed_form_force(ramp_end);
  force_ = TabulatedCurve(foot, end_, kIntervals, [&](double e) {
    return e < ramp_end ? ramp_top * (e - foot) / w : std::max(0.0, closed_form_force(e));
  });
  pressure_ = TabulatedCurve(crossing_, end_, kIntervals,
                             [&](double eta) { return std::max(0.0, excess(eta)); });
  // The uniaxial tangent modulus over the elastic one, largest at the end (sigma_H convex).
  const double elastic = springs_uniaxial_stress(1e-9 * end_) / (1e-9 * end_);
  tangent_ratio_ = std::max(1.0, hugoniot.slope_at_compression(end_) / elastic);
  pressure_tangent_ratio_ = 1.0 + std::max(0.0, excess_slope(end_)) / elastic;
}

namespace {
// A spring's force (strain units) at u_c2, where its second slope starts.
double force_at_c2(const TriLinearStrains& tri) {
  return tri_linear_envelope(tri.c2, tri.c1, tri.c2, tri.b1, tri.b2);
}

// The shear springs' 2 B / 15 at eta: negative shear springs (B < 0, nu > 1/4) are switched off
// once a spring near them has yielded, in the lattice (law_hydro.hpp) and in the continuum's rock
// (law_rock.hpp); in uniaxial strain the spring along z yields first, at eta = c1.
double shear_modulus(const BundleConstants& bundle, const TriLinearStrains& tri, double eta) {
  return bundle.B >= 0 || eta <= tri.c1 ? 2.0 * bundle.B / 15.0 : 0.0;
}
} // namespace

double bundle_uniaxial_cap(const BundleConstants& bundle, const TriLinearStrains& tri) {
  const bool rising =
      bundle.B > 0 || (std::isfinite(tri.c2) && tri.b2 > 0) || (std::isinf(tri.c2) && tri.b1 > 0);
  if (rising) return std::numeric_limits<double>::infinity();
  // Flat beyond u_c2 (or u_c1): as eta grows every spring carries its envelope's top F_top, and
  // <n_z^2> = 1/3 (the shear term is gone: B = 0, or B < 0 switched off).
  const double top = std::isinf(tri.c2) ? tri.c1 : force_at_c2(tri);
  return bundle.A * top / 3.0;
}

double HugoniotStiffening::springs_uniaxial_stress(double eta) const {
  return bundle_uniaxial_stress(bundle_, tri_, eta);
}

double bundle_uniaxial_stress(const BundleConstants& bundle, const TriLinearStrains& tri,
                              double eta) {
  if (!(eta > 0)) return 0.0;
  // <n_z^2 F(eta n_z^2)> of the tri-linear F over its three pieces (closed form in mu).
  const PieceBounds m(tri, eta);
  const double c2_force = force_at_c2(tri);
  const auto p3 = [](double a, double b) { return (b * b * b - a * a * a) / 3.0; };
  const auto p5 = [](double a, double b) { return (pow5(b) - pow5(a)) / 5.0; };
  // A piece no spring reaches is skipped (u_c2 may be infinite: 0 x infinity would be NaN).
  double avg = eta * p5(0.0, m.m1);
  if (m.m1 < 1.0) avg += tri.c1 * (1.0 - tri.b1) * p3(m.m1, m.m2) + tri.b1 * eta * p5(m.m1, m.m2);
  if (m.m2 < 1.0)
    avg += (c2_force - tri.b2 * tri.c2) * p3(m.m2, 1.0) + tri.b2 * eta * p5(m.m2, 1.0);
  return bundle.A * avg + shear_modulus(bundle, tri, eta) * eta;
}

double HugoniotStiffening::excess(double eta) const {
  return hugoniot_.stress_at_compression(eta) - springs_uniaxial_stress(eta);
}

double HugoniotStiffening::excess_slope(double eta) const {
  // d/d eta of <n_z^2 F(eta n_z^2)> = <n_z^4 F'(eta n_z^2)> (F continuous: no boundary terms).
  const PieceBounds m(tri_, eta);
  const double slope =
      (pow5(m.m1) + tri_.b1 * (pow5(m.m2) - pow5(m.m1)) + tri_.b2 * (1.0 - pow5(m.m2))) / 5.0;
  return hugoniot_.slope_at_compression(eta) - bundle_.A * slope -
         shear_modulus(bundle_, tri_, eta);
}

double HugoniotStiffening::closed_form_force(double e) const {
  return (3.0 * excess(e) + 2.0 * e * excess_slope(e)) / bundle_.A;
}

} // namespace sb
