// The seed paper's raw lattice parameters a material card may give, in three groups. Both
// methods' laws read them (the lattice directly, the continuum counterparts over
// continuum.bond_length), so the groups are declared here once and each law's declare_card_keys
// names the groups it reads (law_catalog.hpp); a law with a key of its own declares it itself.
// Declaring a group twice is harmless: the second call finds the keys and adds nothing.
#pragma once

#include "workbench/physics/hugoniot_stiffening.hpp"

#include <memory>
#include <string>

namespace sb {

class Schema;
struct Body;

/// lattice.un_star, lattice.us_star: tensile and shear break deformations (Eq. 2, 4).
void declare_break_keys(Schema& card);
/// lattice.uc1, uc2, beta_c1, beta_c2, lambda_dp: the tri-linear hydro-compressive spring with
/// damage-plastic coupling (Eq. 10-19); lattice.hugoniot_stress: its Hugoniot stiffening.
void declare_hydro_keys(Schema& card);
/// lattice.v_ref, lattice.alpha: the strain-rate dependence of the yield deformations (Eq. 20-22).
void declare_rate_keys(Schema& card);

/// The tri-linear envelope of a body's hydro springs in strain units over the bond length l, as the
/// continuum's rock laws read it: lattice.uc1 / l (or strength.compressive / E), lattice.uc2 / l
/// (infinite without it), beta_c1 and beta_c2 (0 without them). Throws InputError, `where` (the
/// body and its law) first, when uc1 is missing or 0 < uc1 < uc2 or beta <= 1 fails.
TriLinearStrains hydro_strains(const Body& body, double l, const std::string& where);

/// The Hugoniot stiffening of a body's hydro springs (lattice.hugoniot_stress = max_stress) from
/// its card's [eos], density and elastic set, on the envelope `tri` (strain units). Throws
/// InputError naming `where` (the body and its law) when the card has no [eos] or the Hugoniot
/// cannot be followed.
std::shared_ptr<const HugoniotStiffening> hugoniot_stiffening(const Body& body, double max_stress,
                                                              TriLinearStrains tri,
                                                              const std::string& where);

} // namespace sb
