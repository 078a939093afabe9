// The seed paper's raw lattice parameters a material card may give, in three groups. Both
// methods' laws read them (the lattice directly, the continuum counterparts over
// continuum.bond_length), so the groups are declared here once and each law's declare_card_keys
// names the groups it reads (law_catalog.hpp); a law with a key of its own declares it itself.
// Declaring a group twice is harmless: the second call finds the keys and adds nothing.
#pragma once

namespace sb {

class Schema;

/// lattice.un_star, lattice.us_star: tensile and shear break deformations (Eq. 2, 4).
void declare_break_keys(Schema& card);
/// lattice.uc1, uc2, beta_c1, beta_c2, lambda_dp: the tri-linear hydro-compressive spring with
/// damage-plastic coupling (Eq. 10-19).
void declare_hydro_keys(Schema& card);
/// lattice.v_ref, lattice.alpha: the strain-rate dependence of the yield deformations (Eq. 20-22).
void declare_rate_keys(Schema& card);

} // namespace sb
