// The continuum's case keys ([continuum]), typed: declared once (declare) and read once from a
// checked table (parse), as lattice_settings.hpp does for the lattice.
#pragma once

namespace sb {

class Schema;
class ParameterTable;

struct ContinuumSettings {
  double mesh_size = 1e-3; // m
  /// m: the cards' raw lattice deformations over it are the brittle / rock laws' strains
  /// (continuum.bond_length; by default the lattice's mean bond length, 1.28 x particle size).
  double bond_length = 1.28e-3;
  int degree = 1;
  double cfl = 0.9;
  double viscosity_linear = 0.06;
  double viscosity_quadratic = 1.5;
  bool viscosity = true;

  /// Declares every continuum.* key of a case.
  static void declare(Schema& schema);
  /// The values of a checked table. continuum.bond_length, when the case leaves it out, is
  /// `default_bond_length` exactly, written back to the table as derived from `derived_from`.
  static ContinuumSettings parse(ParameterTable& table, double default_bond_length,
                                 const char* derived_from);
};

} // namespace sb
