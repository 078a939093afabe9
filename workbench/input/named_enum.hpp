// An enum a case file names by strings: one table of (name, value) per enum, a specialization of
// EnumNames, gives the schema's choices, the typed value of a checked string and the name written
// back to summaries, so the strings of a setting are spelled in one place.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sb {

template <class E> struct NamedValue {
  const char* name;
  E value;
};

/// Specialize with `static constexpr NamedValue<E> values[] = {...};`.
template <class E> struct EnumNames;

/// The allowed strings, in the table's order (a schema declaration's choices).
template <class E> std::vector<std::string> enum_choices() {
  std::vector<std::string> names;
  for (const auto& v : EnumNames<E>::values)
    names.emplace_back(v.name);
  return names;
}

/// The value of `name`. The schema checked the string against enum_choices(), so a miss is a bug.
template <class E> E enum_value(const std::string& name) {
  for (const auto& v : EnumNames<E>::values)
    if (name == v.name) return v.value;
  throw std::logic_error("enum_value: '" + name + "' is not in the table the schema checked");
}

template <class E> const char* enum_name(E value) {
  for (const auto& v : EnumNames<E>::values)
    if (v.value == value) return v.name;
  throw std::logic_error("enum_name: a value missing from its table");
}

} // namespace sb
