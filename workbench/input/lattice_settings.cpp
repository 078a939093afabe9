#include "workbench/input/lattice_settings.hpp"

#include "workbench/base/lanczos.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/case_schema.hpp"
#include "workbench/input/parameters.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb {

void LatticeSettings::declare(Schema& s) {
  using T = ParamType;
  const Dimension per_time{0, 0, -1};
  positive(s.declare("lattice.particle_size", T::number, dim::length,
                     "DLSM particle size d = the tet mesh size (the paper's: ~1e5 particles at "
                     "1 mm on its plate; the mean bond length is ~1.28 d, the mean nearest "
                     "spacing ~0.95 d, both printed by `check`)",
                     "\"1 mm\""));
  s.declare("lattice.alpha", T::string, dim::none,
            "lattice coefficient alpha3D: local (per particle), global (Eq. 7 per body), "
            "relaxed (local, stiffened by the measured non-affine relaxation 1/kappa_M: the "
            "mode whose ensemble mean converges to the card, README 'Lattice accuracy') or "
            "matched (local, k_n and k_s each scaled so that the calibration cube's relaxed M "
            "and G are the card's, README 'Material-point driver')",
            "\"relaxed\"")
      .choices = enum_choices<AlphaMode>();
  s.declare("lattice.thresholds", T::string, dim::none,
            "what the bond laws' yield and break deformations (u_c1, u_c2, u_n*, u_s*, and the "
            "rate law's v_ref) refer to: displacement (the seed's: the same for every bond of a "
            "body), strain (scaled by l / continuum.bond_length: every bond yields at the "
            "strain the continuum's spring bundle does) or equalized (strain's, the normal "
            "thresholds of each bond also times its strain over the applied one in a relaxed "
            "hydrostatic strain, measured at setup: every bond yields at the card's strain "
            "along that path; README 'Material-point driver')",
            "\"displacement\"")
      .choices = enum_choices<ThresholdMode>();
  s.declare(
       "lattice.fabric", T::string, dim::none,
       "direction dependence of the springs: as_built (Eq. 5-6 in every direction; a "
       "gmsh lattice of a thin plate is then stiffer across it: `check` prints M along x, "
       "y, z) or axial (each body's springs times c (1 + a P2(n_z)), a and c such that its "
       "interior's affine uniaxial-strain modulus along z is the mean of those along x and "
       "y and their mean is kept; a body with fewer than 100 interior particles is fitted on all "
       "its bonds, and one whose fit asks for |a| >= 0.5 is left as built with a warning; "
       "README 'The lattice is not isotropic')",
       "\"as_built\"")
      .choices = enum_choices<FabricMode>();
  s.declare("lattice.gauge", T::string, dim::none,
            "stress gauge: slab (Eq. 8 averaged over the planes within d of the gauge plane), "
            "plane (the literal Eq. 8) or virial (particle virial of the slab's particles)",
            "\"slab\"")
      .choices = enum_choices<GaugeKind>();
  s.declare("lattice.gauge_force", T::string, dim::none,
            "the force of a cut bond the gauge sums: spring (the bond's own normal and shear "
            "spring forces, the seed's Eq. 8) or pair (the force the bond's two particles exchange "
            "in the equations of motion: with the conservative shear the multi-body shear's "
            "H_i g_ij - H_j g_ji in place of the shear spring's force, so that a plane's gauge is "
            "exactly the force one side exerts on the other)",
            "\"spring\"")
      .choices = enum_choices<GaugeForce>();
  s.declare("lattice.shear", T::string, dim::none,
            "multi-body shear force form: conservative (energy-keeping), paper (the seed's "
            "Eq. 3-4 as written) or none (the classic normal-spring lattice: nu = 1/4 whatever "
            "the card says, springs from the card's E)",
            "\"conservative\"")
      .choices = enum_choices<ShearForm>();
  between(s.declare("lattice.dt_safety", T::number, dim::none,
                    "time step = safety x the critical step 2 / omega_max of lattice.time_step",
                    "0.5"),
          1e-3, 1.0);
  s.declare(
       "lattice.time_step", T::string, dim::none,
       "where omega_max comes from: bound (Gershgorin row sums of M^-1 K, 1.5-1.8 x the "
       "true omega_max on the lattices measured, no iteration) or measured (30 Lanczos steps on "
       "the "
       "bonded springs at setup, plus a bound of the contact's rows; dt_safety <= 0.95, 0.9 as "
       "the continuum's cfl; README 'Time step')",
       "\"bound\"")
      .choices = enum_choices<TimeStepMode>();
  between(s.declare("lattice.porosity", T::number, dim::none,
                    "fraction of particles removed at random (paper Sec. 3.4)", "0.0"),
          0.0, 0.9);
  s.declare("lattice.seed", T::integer, dim::none, "random seed for porosity", "1");
  non_negative(s.declare("lattice.realization", T::integer, dim::none,
                         "which lattice of this particle size: r >= 1 moves every node by a "
                         "seeded random step (mesh_realization.hpp), r = 0 is gmsh's mesh as is; "
                         "`run --realizations N` runs r = 1 ... N",
                         "1"));
  s.declare("lattice.porous_bodies", T::string_list, dim::none,
            "bodies that lose particles to porosity ([] = every body but the flyer)", "[]");
  non_negative(s.declare("lattice.damping", T::number, per_time,
                         "mass-proportional damping coefficient (0 = none)", "0.0"));
  between(s.declare("lattice.bond_viscosity", T::number, dim::none,
                    "damping ratio zeta of a dashpot beside every normal spring, c = 2 zeta "
                    "sqrt(k_n m_i m_j / (m_i + m_j)) on the bond's relative normal velocity: the "
                    "lattice's shock viscosity, which damps the ringing behind a shock front (0 = "
                    "none, the seed's lattice)",
                    "0.0"),
          0.0, 1.0);
  positive(s.declare("lattice.contact_stiffness_factor", T::number, dim::none,
                     "contact spring / the normal stiffness K_p = sum k_n (n_b . n_p)^2 with "
                     "which a surface particle is held to its body (surface_contact.hpp); 2 is "
                     "the softest that gives the bulk front's own rise (README)",
                     "2.0"));
}

LatticeSettings LatticeSettings::parse(const ParameterTable& t,
                                       const std::vector<std::string>& bodies) {
  LatticeSettings L;
  L.particle_size = t.number("lattice.particle_size");
  L.alpha_mode = enum_value<AlphaMode>(t.string("lattice.alpha"));
  L.shear_form = enum_value<ShearForm>(t.string("lattice.shear"));
  L.gauge_kind = enum_value<GaugeKind>(t.string("lattice.gauge"));
  L.gauge_force = enum_value<GaugeForce>(t.string("lattice.gauge_force"));
  L.thresholds = enum_value<ThresholdMode>(t.string("lattice.thresholds"));
  L.fabric = enum_value<FabricMode>(t.string("lattice.fabric"));
  // The match fits the conservative form's energies; the paper's pair-applied shear has none.
  if (L.alpha_mode == AlphaMode::matched && L.shear_form == ShearForm::paper)
    throw InputError(fmt::format("{}: key 'lattice.alpha': \"matched\" fits the energies of the "
                                 "conservative shear springs, and lattice.shear = \"paper\" has "
                                 "none (expected lattice.alpha = \"relaxed\" with it)",
                                 t.file_label()));
  L.dt_safety = t.number("lattice.dt_safety");
  L.time_step = enum_value<TimeStepMode>(t.string("lattice.time_step"));
  if (L.time_step == TimeStepMode::measured && L.shear_form == ShearForm::paper)
    throw InputError(fmt::format("{}: key 'lattice.time_step': \"measured\" needs a symmetric "
                                 "stiffness, and lattice.shear = \"paper\" has none (expected "
                                 "lattice.time_step = \"bound\" with it)",
                                 t.file_label()));
  // The measured omega is the top frequency itself (from below, by Lanczos), not a bound above it.
  if (L.time_step == TimeStepMode::measured && L.dt_safety > kLanczosMargin)
    throw InputError(fmt::format("{}: key 'lattice.dt_safety': {} with lattice.time_step = "
                                 "\"measured\" leaves too little for what the Lanczos estimate "
                                 "of omega_max, which approaches it from below, may miss "
                                 "(expected a value <= {}; 0.9 as the continuum's cfl)",
                                 t.file_label(), L.dt_safety, kLanczosMargin));
  L.porosity = t.number("lattice.porosity");
  L.seed = t.integer("lattice.seed");
  L.realization = t.integer("lattice.realization");
  L.porous_bodies = t.string_list("lattice.porous_bodies");
  require_case_bodies(t, "lattice.porous_bodies", L.porous_bodies, bodies);
  L.damping = t.number("lattice.damping");
  L.bond_viscosity = t.number("lattice.bond_viscosity");
  L.contact_stiffness_factor = t.number("lattice.contact_stiffness_factor");
  return L;
}

} // namespace sb
