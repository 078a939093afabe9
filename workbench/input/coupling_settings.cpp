#include "workbench/input/coupling_settings.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/case_schema.hpp"
#include "workbench/input/parameters.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace sb {

void CouplingSettings::declare(Schema& s) {
  using T = ParamType;
  s.declare("coupling.lattice_region.bodies", T::string_list, dim::none,
            "bodies wholly in the lattice region of a coupled run (the continuum takes the rest)",
            "[]");
  s.declare("coupling.lattice_region.z_max", T::number, dim::length,
            "the lattice region also covers every body below this z (the interface plane is the "
            "highest of this and the listed bodies' tops)");
  positive(s.declare("coupling.overlap", T::number, dim::none,
                     "width of the overlap where both models carry the scene, in units of "
                     "lattice.particle_size, from the interface plane toward the continuum",
                     "4.0"));
  s.declare("coupling.method", T::string, dim::none,
            "coupling method: bridging (the bridging-domain method, Xiao & Belytschko 2004: "
            "energies blended across the overlap, velocities tied by Lagrange multipliers)",
            "\"bridging\"")
      .choices = enum_choices<CouplingMethod>();
}

std::optional<CouplingSettings> CouplingSettings::parse(const ParameterTable& t,
                                                        const std::vector<std::string>& bodies) {
  const char* keys[] = {"coupling.lattice_region.bodies", "coupling.lattice_region.z_max",
                        "coupling.overlap", "coupling.method"};
  if (std::none_of(std::begin(keys), std::end(keys), [&](const char* k) { return t.given(k); }))
    return std::nullopt;
  CouplingSettings c;
  c.lattice_bodies = t.string_list("coupling.lattice_region.bodies");
  require_case_bodies(t, "coupling.lattice_region.bodies", c.lattice_bodies, bodies);
  if (t.has("coupling.lattice_region.z_max")) c.z_max = t.number("coupling.lattice_region.z_max");
  if (c.lattice_bodies.empty() && !c.z_max)
    throw InputError(fmt::format("{}: missing key 'coupling.lattice_region.bodies' or "
                                 "'coupling.lattice_region.z_max' (a coupling needs a lattice "
                                 "region)",
                                 t.file_label()));
  c.overlap_per_particle_size = t.number("coupling.overlap");
  c.method = enum_value<CouplingMethod>(t.string("coupling.method"));
  return c;
}

} // namespace sb
