// Declared parameters, in the spirit of deal.II's ParameterHandler and MOOSE's InputParameters:
// every key is declared once with its type, dimension, default and doc string. A TOML file is
// checked against the declarations: unknown keys are refused with the nearest valid key, values of
// the wrong dimension are refused naming file, key, value and the expected dimension.
//
// Keys are dotted paths ("impact.velocity"). A '*' segment matches one name chosen by the file
// ("bodies.*.material" matches "bodies.flyer.material"), so a case can name its own bodies.
#pragma once

#include "workbench/input/units.hpp"

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sb {

enum class ParamType { number, integer, boolean, string, string_list };

struct ParamDecl {
  std::string key;
  ParamType type = ParamType::number;
  Dimension dimension = dim::none;     // for numbers
  std::optional<std::string> fallback; // default as the file would write it ("0.5", "\"local\"")
  std::vector<std::string> choices;    // allowed strings, when non-empty
  std::optional<double> min;           // inclusive bounds on numbers (SI)
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string doc;
};

/// Bounds helpers for declarations: `positive(s.declare(...))`.
inline ParamDecl& positive(ParamDecl& d) {
  d.min = 0.0;
  d.min_exclusive = true;
  return d;
}
inline ParamDecl& non_negative(ParamDecl& d) {
  d.min = 0.0;
  return d;
}
inline ParamDecl& between(ParamDecl& d, double lo, double hi) {
  d.min = lo;
  d.max = hi;
  return d;
}

class Schema {
public:
  /// Declares a key. Returns the declaration for chaining bounds and choices.
  ParamDecl& declare(std::string key, ParamType type, Dimension dimension, std::string doc,
                     std::optional<std::string> fallback = std::nullopt);
  const ParamDecl* match(const std::string& key) const;
  std::string nearest(const std::string& key) const;
  const std::deque<ParamDecl>& declarations() const { return decls_; }
  /// A Markdown table of every key (for the README / `shockbench keys`).
  std::string describe() const;

private:
  std::deque<ParamDecl> decls_; // deque: references from declare() stay valid
};

/// One checked value; numbers are SI.
struct ParamValue {
  ParamType type = ParamType::number;
  double number = 0;
  long integer = 0;
  bool boolean = false;
  std::string text;
  std::vector<std::string> list;
  std::string source; // the file (or "--set") it came from
};

class ParameterTable {
public:
  ParameterTable(const Schema& schema, std::string file_label);

  /// Parses TOML text and adds every leaf, checking it against the schema.
  void load_text(const std::string& toml_text);
  /// Reads and loads the file named by file_label().
  void load_file();
  /// Applies "key=value" (value as TOML, or taken as a string when it does not parse).
  void apply_override(const std::string& assignment);

  bool has(const std::string& key) const;   // set explicitly or has a default
  bool given(const std::string& key) const; // set explicitly (file or --set)
  /// Where a given key's value came from: the file's label, "--set", "from <key>"; "" if not given.
  std::string source(const std::string& key) const;
  /// Stores a string value derived from another key (`source` names it, as the resolved case
  /// shows); checked against the schema like any other value.
  void set_derived(const std::string& key, const std::string& text, const std::string& source);
  double number(const std::string& key) const;
  std::optional<double> optional_number(const std::string& key) const;
  long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::vector<std::string> string_list(const std::string& key) const;

  /// Names taken by the '*' after `prefix`: instances("bodies") -> {"flyer", "marble1", ...}.
  std::vector<std::string> instances(const std::string& prefix) const;

  /// Every key that is set or defaulted, numbers written back with their SI unit, as TOML.
  std::string resolved_toml() const;

  const std::string& file_label() const { return file_; }

private:
  friend struct ParameterTableAccess; // the TOML-facing helpers in parameters.cpp
  const ParamValue& get(const std::string& key, ParamType type) const;

  const Schema& schema_;
  std::string file_;
  std::map<std::string, ParamValue> values_;
  mutable std::map<std::string, ParamValue> defaults_;
};

/// Levenshtein distance, for "did you mean" suggestions.
size_t edit_distance(const std::string& a, const std::string& b);

} // namespace sb
