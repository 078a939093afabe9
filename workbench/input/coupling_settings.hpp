// The continuum-to-lattice handoff's case keys ([coupling]), typed: declared once (declare) and
// read once (parse), as lattice_settings.hpp does for the lattice. A case has a coupling when it
// gives any of the keys. The lattice region is every listed body and everything below
// lattice_region.z_max; its top is the interface plane z_i (the highest of the listed bodies'
// tops and z_max), the overlap runs from z_i to z_i + overlap x d, the lattice covers z <= z_i +
// overlap x d and the continuum z >= z_i (coupling/bridging_domain.hpp).
#pragma once

#include "workbench/input/named_enum.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sb {

class Schema;
class ParameterTable;

/// bridging: the bridging-domain method (Xiao & Belytschko 2004).
enum class CouplingMethod { bridging };
template <> struct EnumNames<CouplingMethod> {
  static constexpr NamedValue<CouplingMethod> values[] = {{"bridging", CouplingMethod::bridging}};
};

struct CouplingSettings {
  std::vector<std::string> lattice_bodies; // bodies wholly in the lattice region
  std::optional<double> z_max;             // m: the lattice region also covers z <= z_max
  double overlap_per_particle_size = 4;    // the overlap's width over lattice.particle_size
  CouplingMethod method = CouplingMethod::bridging;
  // Filled by load_scene from the geometry: the interface plane and the overlap's far end, m.
  double interface_z = 0;
  double overlap_end_z = 0;

  /// Declares every coupling.* key of a case.
  static void declare(Schema& schema);
  /// The coupling of a checked table, or nullopt when it gives no coupling key; `bodies` are
  /// the case's body names (lattice_region.bodies must name them). Throws InputError.
  static std::optional<CouplingSettings> parse(const ParameterTable& table,
                                               const std::vector<std::string>& bodies);
};

} // namespace sb
