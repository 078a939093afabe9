#include "workbench/input/dlsm_card_keys.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/parameters.hpp"
#include "workbench/input/scene.hpp"

#include <limits>
#include <string>

namespace sb {
namespace {
bool declared(const Schema& s, const char* key) {
  for (const auto& d : s.declarations())
    if (d.key == key) return true;
  return false;
}
} // namespace

void declare_break_keys(Schema& s) {
  if (declared(s, "lattice.un_star")) return;
  using T = ParamType;
  for (const char* k : {"un_star", "us_star"})
    s.declare(std::string("lattice.") + k, T::number, dim::length,
              std::string("raw DLSM deformation ") + k + " (paper Eq. 2, 4)")
        .min = 0;
}

void declare_hydro_keys(Schema& s) {
  if (declared(s, "lattice.uc1")) return;
  using T = ParamType;
  for (const char* k : {"uc1", "uc2"})
    s.declare(std::string("lattice.") + k, T::number, dim::length,
              std::string("raw DLSM deformation ") + k + " (paper Eq. 10)")
        .min = 0;
  s.declare("lattice.beta_c1", T::number, dim::none, "stiffness factor after first yield (Eq. 10)");
  s.declare("lattice.beta_c2", T::number, dim::none,
            "stiffness factor after second yield (Eq. 10)");
  between(s.declare("lattice.lambda_dp", T::number, dim::none,
                    "damage (1) - plastic (0) coupling (Eq. 19)"),
          0.0, 1.0);
  positive(
      s.declare("lattice.hugoniot_stress", T::number, dim::stress,
                "follow the card's [eos] Hugoniot in uniaxial strain up to this stress: a "
                "Hugoniot-calibrated compression stiffening of the hydro springs (lattice) and "
                "the Hugoniot's excess as a pressure in the rock laws (continuum); absent: the "
                "seed's tri-linear law (calibrated on the static envelope)"));
}

void declare_rate_keys(Schema& s) {
  if (declared(s, "lattice.v_ref")) return;
  using T = ParamType;
  positive(
      s.declare("lattice.v_ref", T::number, dim::velocity, "reference deformation rate (Eq. 21)"));
  s.declare("lattice.alpha", T::number, dim::none, "rate coefficient (Eq. 21-22)").min = 0;
}

TriLinearStrains hydro_strains(const Body& body, double l, const std::string& where) {
  const MaterialCard& m = body.material;
  TriLinearStrains tri;
  if (const auto uc1 = m.law_constant("lattice.uc1"))
    tri.c1 = *uc1 / l;
  else if (m.strength.compressive)
    tri.c1 = *m.strength.compressive / body.elastic.E;
  else
    throw InputError(where + "needs lattice.uc1 or strength.compressive");
  const auto uc2 = m.law_constant("lattice.uc2");
  tri.c2 = uc2 ? *uc2 / l : std::numeric_limits<double>::infinity();
  tri.b1 = m.law_constant("lattice.beta_c1").value_or(0.0);
  tri.b2 = m.law_constant("lattice.beta_c2").value_or(0.0);
  if (!(tri.c1 > 0) || !(tri.c2 > tri.c1))
    throw InputError(where + "needs 0 < uc1 < uc2 (lattice.uc1, lattice.uc2)");
  if (tri.b1 > 1 || tri.b2 > 1) throw InputError(where + "needs beta <= 1");
  return tri;
}

std::shared_ptr<const HugoniotStiffening> hugoniot_stiffening(const Body& body, double max_stress,
                                                              TriLinearStrains tri,
                                                              const std::string& where) {
  const MaterialCard& m = body.material;
  if (!m.eos)
    throw InputError(where + ": lattice.hugoniot_stress needs an [eos] table (C0, s) in the card " +
                     m.file.string());
  return std::make_shared<const HugoniotStiffening>(
      LinearHugoniot{m.density, m.eos->C0, m.eos->s},
      BundleConstants::from_young(body.elastic.E, body.elastic.nu), tri, max_stress, where.c_str());
}

} // namespace sb
