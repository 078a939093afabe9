#include "workbench/input/units.hpp"
#include "workbench/base/text.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <stdexcept>
#include <unordered_map>

namespace sb {
namespace {

struct UnitDef {
  double factor;
  Dimension dimension;
};

const std::unordered_map<std::string, UnitDef>& unit_table() {
  static const std::unordered_map<std::string, UnitDef> table = {
      // length
      {"m", {1.0, dim::length}},
      {"km", {1e3, dim::length}},
      {"cm", {1e-2, dim::length}},
      {"mm", {1e-3, dim::length}},
      {"um", {1e-6, dim::length}},
      {"µm", {1e-6, dim::length}},
      {"nm", {1e-9, dim::length}},
      // time
      {"s", {1.0, dim::time}},
      {"ms", {1e-3, dim::time}},
      {"us", {1e-6, dim::time}},
      {"µs", {1e-6, dim::time}},
      {"ns", {1e-9, dim::time}},
      // mass
      {"kg", {1.0, dim::mass}},
      {"g", {1e-3, dim::mass}},
      // stress
      {"Pa", {1.0, dim::stress}},
      {"kPa", {1e3, dim::stress}},
      {"MPa", {1e6, dim::stress}},
      {"GPa", {1e9, dim::stress}},
      // force and energy
      {"N", {1.0, Dimension{1, 1, -2}}},
      {"J", {1.0, Dimension{1, 2, -2}}},
  };
  return table;
}

// One factor "name" or "name^p".
UnitDef parse_factor(const std::string& token, std::string_view whole) {
  std::string name = token;
  int power = 1;
  if (auto caret = token.find('^'); caret != std::string::npos) {
    name = token.substr(0, caret);
    const std::string p = token.substr(caret + 1);
    char* end = nullptr;
    const long v = std::strtol(p.c_str(), &end, 10);
    if (p.empty() || *end != '\0')
      throw std::invalid_argument(
          fmt::format("unit '{}': power '{}' is not an integer", std::string(whole), p));
    power = static_cast<int>(v);
  }
  const auto& table = unit_table();
  const auto it = table.find(name);
  if (it == table.end())
    throw std::invalid_argument(fmt::format(
        "unit '{}': unknown unit '{}' (known: m mm um km s ms us ns kg g Pa kPa MPa GPa N J)",
        std::string(whole), name));
  return {std::pow(it->second.factor, power), it->second.dimension.pow(power)};
}

} // namespace

std::string dimension_name(Dimension d) {
  if (d == dim::none) return "dimensionless";
  if (d == dim::length) return "length (m)";
  if (d == dim::time) return "time (s)";
  if (d == dim::mass) return "mass (kg)";
  if (d == dim::velocity) return "velocity (m/s)";
  if (d == dim::stress) return "stress (Pa)";
  if (d == dim::density) return "density (kg/m^3)";
  if (d == dim::area) return "area (m^2)";
  return fmt::format("kg^{} m^{} s^{}", d.mass, d.length, d.time);
}

std::string si_unit(Dimension d) {
  if (d == dim::none) return "";
  if (d == dim::length) return "m";
  if (d == dim::time) return "s";
  if (d == dim::mass) return "kg";
  if (d == dim::velocity) return "m/s";
  if (d == dim::stress) return "Pa";
  if (d == dim::density) return "kg/m^3";
  if (d == dim::area) return "m^2";
  std::string out;
  auto add = [&](const char* sym, int e) {
    if (e == 0) return;
    if (!out.empty()) out += "*";
    out += e == 1 ? std::string(sym) : fmt::format("{}^{}", sym, e);
  };
  add("kg", d.mass);
  add("m", d.length);
  add("s", d.time);
  return out;
}

Quantity parse_unit(std::string_view unit) {
  const std::string u = trim(unit);
  Quantity q{1.0, dim::none, true};
  if (u.empty()) {
    q.had_unit = false;
    return q;
  }
  // Split on '/' and '*' (and spaces inside a product): everything after a '/' divides.
  size_t pos = 0;
  bool divide = false;
  while (pos < u.size()) {
    size_t next = u.find_first_of("/* ", pos);
    const std::string token =
        u.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    if (token.empty()) {
      if (next == std::string::npos) break;
      if (u[next] == '/') divide = true;
      pos = next + 1;
      continue;
    }
    const UnitDef f = parse_factor(token, u);
    if (divide) {
      q.value /= f.factor;
      q.dimension = q.dimension * f.dimension.pow(-1);
    } else {
      q.value *= f.factor;
      q.dimension = q.dimension * f.dimension;
    }
    divide = false;
    if (next == std::string::npos) break;
    if (u[next] == '/') divide = true;
    pos = next + 1;
  }
  return q;
}

Quantity parse_quantity(std::string_view text) {
  const std::string s = trim(text);
  if (s.empty()) throw std::invalid_argument("empty value (expected a number with a unit)");
  const char* begin = s.c_str();
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  if (end == begin)
    throw std::invalid_argument(
        fmt::format("'{}' does not start with a number (expected e.g. \"40 GPa\")", s));
  if (!std::isfinite(number)) throw std::invalid_argument(fmt::format("'{}' is not finite", s));
  Quantity unit = parse_unit(std::string_view(end));
  unit.value *= number;
  return unit;
}

std::string format_quantity(double si_value, Dimension d) {
  const std::string u = si_unit(d);
  if (u.empty()) return fmt::format("{:.17g}", si_value);
  return fmt::format("{:.17g} {}", si_value, u);
}

} // namespace sb
