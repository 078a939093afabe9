#include "workbench/input/case_schema.hpp"

#include "workbench/input/law_pairs.hpp"

namespace sb {

const Schema& case_schema() {
  static const Schema schema = [] {
    Schema s;
    using T = ParamType;
    const Dimension per_time{0, 0, -1};
    s.declare("title", T::string, dim::none, "one-line description of the scene", "\"\"");
    s.declare("description", T::string, dim::none, "free text", "\"\"");

    s.declare("geometry.file", T::string, dim::none, "gmsh .geo file, relative to the case file");
    s.declare("geometry.parameters.*", T::number, dim::length,
              "override of a DefineConstant of the .geo (a length)");

    s.declare("materials.dir", T::string, dim::none,
              "folder of material cards, relative to the case file", "\"../materials\"");
    s.declare("bodies.*.material", T::string, dim::none,
              "material card name (a file <name>.toml in materials.dir)");
    s.declare("bodies.*.elastic_set", T::string, dim::none,
              "elastic set of the card (default: the card's default_elastic_set)", "\"default\"");
    between(s.declare("bodies.*.nu", T::number, dim::none,
                      "override of the elastic set's Poisson's ratio (E stays the set's)"),
            0.0, 0.499);
    s.declare("bodies.*.law", T::string, dim::none,
              "both methods' law, the lattice's and its continuum counterpart: elastic / "
              "elastic, brittle / brittle, hydro / rock, hydro_rate / rock_rate (lattice_law "
              "and continuum_law, when given, override one side)")
        .choices = law_pair_names();
    s.declare("bodies.*.lattice_law", T::string, dim::none,
              "DLSM constitutive law (default: bodies.*.law's, else elastic)", "\"elastic\"")
        .choices = {"elastic", "brittle", "hydro", "hydro_rate"};
    s.declare("bodies.*.continuum_law", T::string, dim::none,
              "continuum constitutive law (default: the counterpart of bodies.*.law, else "
              "elastic)",
              "\"elastic\"")
        .choices = {"elastic", "brittle", "eos_j2", "rock", "rock_rate"};
    for (const char* k : {"un_star", "us_star", "uc1", "uc2"})
      non_negative(s.declare(std::string("bodies.*.lattice.") + k, T::number, dim::length,
                             std::string("override of the card's lattice.") + k));
    for (const char* k : {"beta_c1", "beta_c2", "alpha"})
      s.declare(std::string("bodies.*.lattice.") + k, T::number, dim::none,
                std::string("override of the card's lattice.") + k);
    between(s.declare("bodies.*.lattice.lambda_dp", T::number, dim::none,
                      "override of the card's lattice.lambda_dp"),
            0.0, 1.0);
    positive(s.declare("bodies.*.lattice.v_ref", T::number, dim::velocity,
                       "override of the card's lattice.v_ref"));

    s.declare("impact.flyer", T::string, dim::none, "body that moves at the impact velocity",
              "\"flyer\"");
    positive(s.declare("impact.velocity", T::number, dim::velocity,
                       "impact velocity of the flyer, along +z"));
    positive(s.declare("time.end", T::number, dim::time, "simulated time (from t = 0)"));

    s.declare("gauges.*.surface", T::string, dim::none, "physical surface of the gauge plane");
    positive(s.declare("gauges.*.radius", T::number, dim::length,
                       "radius of the gauge disk around the plane's centre"));

    s.declare("boundary.rollers", T::string_list, dim::none,
              "surfaces with zero normal displacement (uniaxial strain)", "[]");

    positive(s.declare("lattice.particle_size", T::number, dim::length,
                       "DLSM particle size d = the tet mesh size (the paper's: ~1e5 particles at "
                       "1 mm on its plate; the mean bond length is ~1.28 d, the mean nearest "
                       "spacing ~0.95 d, both printed by `check`)",
                       "\"1 mm\""));
    s.declare("lattice.alpha", T::string, dim::none,
              "lattice coefficient alpha3D: local (per particle), global (Eq. 7 per body) or "
              "relaxed (local, stiffened by the measured non-affine relaxation 1/kappa_M: the "
              "mode whose ensemble mean converges to the card, README 'Lattice accuracy')",
              "\"relaxed\"")
        .choices = {"local", "global", "relaxed"};
    s.declare("lattice.gauge", T::string, dim::none,
              "stress gauge: slab (Eq. 8 averaged over the planes within d of the gauge plane), "
              "plane (the literal Eq. 8) or virial (particle virial of the slab's particles)",
              "\"slab\"")
        .choices = {"slab", "plane", "virial"};
    s.declare("lattice.shear", T::string, dim::none,
              "multi-body shear force form: conservative (energy-keeping), paper (the seed's "
              "Eq. 3-4 as written) or none (the classic normal-spring lattice: nu = 1/4 whatever "
              "the card says, springs from the card's E)",
              "\"conservative\"")
        .choices = {"conservative", "paper", "none"};
    between(s.declare("lattice.dt_safety", T::number, dim::none,
                      "time step = safety x the stability bound", "0.5"),
            1e-3, 1.0);
    auto& por = s.declare("lattice.porosity", T::number, dim::none,
                          "fraction of particles removed at random (paper Sec. 3.4)", "0.0");
    por.min = 0.0;
    por.max = 0.9;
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
    positive(s.declare("lattice.contact_stiffness_factor", T::number, dim::none,
                       "contact spring / the normal stiffness K_p = sum k_n (n_b . n_p)^2 with "
                       "which a surface particle is held to its body (surface_contact.hpp); 2 is "
                       "the softest that gives the bulk front's own rise (README)",
                       "2.0"));

    positive(
        s.declare("continuum.mesh_size", T::number, dim::length, "hex mesh size h", "\"1 mm\""));
    between(s.declare("continuum.degree", T::integer, dim::none, "FE_Q degree", "1"), 1, 2);
    positive(s.declare("continuum.bond_length", T::number, dim::length,
                       "the length the cards' raw lattice deformations (lattice.un_star, us_star, "
                       "uc1, uc2) are divided by to give the continuum brittle and rock laws' "
                       "strains; default: the mean bond length of the scene's lattice, 1.28 x "
                       "lattice.particle_size, where each pair yields at the lattice's strain "
                       "(written back to scene.toml as derived)"));
    between(s.declare(
                "continuum.cfl", T::number, dim::none,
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

    s.declare("sweep.vary", T::string_list, dim::none,
              "the grid `shockbench sweep` runs when no --vary is given (KEY=V1,V2,...)", "[]");
    s.declare("experiment.gauges", T::string, dim::none,
              "digitised experimental gauge histories (gauges.csv format), relative to the case");

    auto& gi = s.declare("output.gauge_interval", T::number, dim::time,
                         "time between rows of gauges.csv (at most 10 ns)", "\"10 ns\"");
    gi.min = 0.0;
    gi.min_exclusive = true;
    gi.max = 10e-9 * (1.0 + 1e-12); // "10 ns" parses to 1e-8 within rounding
    non_negative(s.declare("output.snapshot_interval", T::number, dim::time,
                           "time between VTU snapshots (0 = none)", "0.0"));
    return s;
  }();
  return schema;
}

} // namespace sb
