// Physical quantities with units: "40 GPa", "0.03 mm", "255 mm/s", "2680 kg/m^3".
//
// Every value read from a card or a case goes through parse_quantity(), which returns the value in
// SI together with its dimension (exponents of mass, length and time). A bare number is taken as
// SI. Callers compare the dimension with the one the key declares (see parameters.hpp).
#pragma once

#include <string>
#include <string_view>

namespace sb {

/// Exponents of the SI base dimensions mass (M), length (L), time (T).
struct Dimension {
  int mass = 0;
  int length = 0;
  int time = 0;

  friend bool operator==(Dimension a, Dimension b) {
    return a.mass == b.mass && a.length == b.length && a.time == b.time;
  }
  friend bool operator!=(Dimension a, Dimension b) { return !(a == b); }
  Dimension operator*(Dimension o) const {
    return {mass + o.mass, length + o.length, time + o.time};
  }
  Dimension pow(int e) const { return {mass * e, length * e, time * e}; }
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{0, 1, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension mass{1, 0, 0};
inline constexpr Dimension velocity{0, 1, -1};
inline constexpr Dimension stress{1, -1, -2}; // Pa
inline constexpr Dimension density{1, -3, 0};
inline constexpr Dimension area{0, 2, 0};
} // namespace dim

/// Human name of a dimension ("stress (Pa)", "length (m)", or the exponents when unnamed).
std::string dimension_name(Dimension d);

/// The SI unit symbol used when a value of this dimension is written back ("Pa", "m/s").
std::string si_unit(Dimension d);

struct Quantity {
  double value = 0.0; // SI
  Dimension dimension;
  bool had_unit = false; // false for a bare number (taken as SI)
};

/// Parses "<number> [unit expression]". Unit expressions are products and quotients of known
/// units with integer powers: "GPa", "mm/s", "kg/m^3", "g/cm^3", "m/s^2". Throws
/// std::invalid_argument with a message that names what could not be read.
Quantity parse_quantity(std::string_view text);

/// Parses only a unit expression ("mm/s") into its SI factor and dimension.
Quantity parse_unit(std::string_view unit);

/// Formats an SI value with its SI unit, e.g. "4.0e+10 Pa", round-trippable by parse_quantity.
std::string format_quantity(double si_value, Dimension d);

} // namespace sb
