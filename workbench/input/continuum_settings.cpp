#include "workbench/input/continuum_settings.hpp"

#include "workbench/input/parameters.hpp"

#include <fmt/format.h>

namespace sb {

void ContinuumSettings::declare(Schema& s) {
  using T = ParamType;
  positive(s.declare("continuum.mesh_size", T::number, dim::length, "hex mesh size h", "\"1 mm\""));
  between(s.declare("continuum.degree", T::integer, dim::none, "FE_Q degree", "1"), 1, 2);
  positive(s.declare("continuum.bond_length", T::number, dim::length,
                     "the length the cards' raw lattice deformations (lattice.un_star, us_star, "
                     "uc1, uc2) are divided by to give the continuum brittle and rock laws' "
                     "strains; default: the mean bond length of the scene's lattice, 1.28 x "
                     "lattice.particle_size, where each pair yields at the lattice's strain "
                     "(written back to scene.toml as derived)"));
  between(
      s.declare("continuum.cfl", T::number, dim::none,
                "dt = cfl x min(min over cells of h/c with h = V/A_max/degree, 2/omega_max of the "
                "assembled system by Lanczos); 0.9 (LS-DYNA's TSSFAC) is stable for degree 1 "
                "and 2 (setup stops above 0.95 x 2/omega_max and says the largest stable cfl)",
                "0.9"),
      1e-3, 1.0);
  s.declare("continuum.viscosity", T::boolean, dim::none, "artificial bulk viscosity on/off",
            "true");
  non_negative(s.declare("continuum.viscosity_linear", T::number, dim::none,
                         "linear bulk viscosity coefficient", "0.06"));
  non_negative(s.declare("continuum.viscosity_quadratic", T::number, dim::none,
                         "quadratic bulk viscosity coefficient", "1.5"));
}

ContinuumSettings ContinuumSettings::parse(ParameterTable& t, double default_bond_length,
                                           const char* derived_from) {
  ContinuumSettings C;
  C.mesh_size = t.number("continuum.mesh_size");
  C.degree = static_cast<int>(t.integer("continuum.degree"));
  C.cfl = t.number("continuum.cfl");
  C.viscosity = t.boolean("continuum.viscosity");
  C.viscosity_linear = t.number("continuum.viscosity_linear");
  C.viscosity_quadratic = t.number("continuum.viscosity_quadratic");
  if (t.given("continuum.bond_length")) {
    C.bond_length = t.number("continuum.bond_length");
  } else { // the value itself, not its text, so that the default is the product exactly
    C.bond_length = default_bond_length;
    t.set_derived("continuum.bond_length", fmt::format("{:.6g} mm", C.bond_length * 1e3),
                  derived_from);
  }
  return C;
}

} // namespace sb
