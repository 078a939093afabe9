#include "workbench/input/case_schema.hpp"

#include "workbench/base/error.hpp"

#include "workbench/input/continuum_settings.hpp"
#include "workbench/input/coupling_settings.hpp"
#include "workbench/input/lattice_settings.hpp"
#include "workbench/input/law_catalog.hpp"
#include "workbench/input/law_pairs.hpp"
#include "workbench/input/material.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb {

void require_case_bodies(const ParameterTable& t, const std::string& key,
                         const std::vector<std::string>& names,
                         const std::vector<std::string>& bodies) {
  for (const auto& b : names)
    if (std::find(bodies.begin(), bodies.end(), b) == bodies.end())
      throw InputError(fmt::format("{}: key '{}': \"{}\" is not a body of the case (expected one "
                                   "of its [bodies.*] names)",
                                   t.file_label(), key, b));
}

const Schema& case_schema() {
  static const Schema schema = [] {
    Schema s;
    using T = ParamType;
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
    std::string pairs;
    for (const auto& p : law_pairs())
      pairs += (pairs.empty() ? "" : ", ") + p.lattice + " / " + p.continuum;
    s.declare("bodies.*.law", T::string, dim::none,
              "both methods' law, the lattice's and its continuum counterpart: " + pairs +
                  " (lattice_law and continuum_law, when given, override one side)")
        .choices = law_pair_names();
    s.declare("bodies.*.lattice_law", T::string, dim::none,
              "DLSM constitutive law (default: bodies.*.law's, else elastic)", "\"elastic\"")
        .choices = registered_law_names(LawMethod::lattice);
    s.declare("bodies.*.continuum_law", T::string, dim::none,
              "continuum constitutive law (default: the counterpart of bodies.*.law, else "
              "elastic)",
              "\"elastic\"")
        .choices = registered_law_names(LawMethod::continuum);
    // The card keys the laws read (law_catalog.hpp), each with the card's type and bounds.
    for (const auto& card_key : law_key_schema().declarations()) {
      ParamDecl& d = s.declare("bodies.*." + card_key.key, card_key.type, card_key.dimension,
                               "override of the card's " + card_key.key);
      d.min = card_key.min;
      d.max = card_key.max;
      d.min_exclusive = card_key.min_exclusive;
      d.max_exclusive = card_key.max_exclusive;
    }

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

    LatticeSettings::declare(s);
    ContinuumSettings::declare(s);
    CouplingSettings::declare(s);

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
