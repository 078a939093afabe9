// The laws the methods carry, as the input layer sees them: each method's registry (the type list
// in lattice/law_registry.hpp, continuum/law_registry.hpp) adds one LawDeclaration per law here
// when the program starts, so that the case schema's law names, the pairs bodies.X.law names
// and the material card's law keys all come from the laws themselves. A law declares
//   static constexpr const char* name;                 its case-file name
//   static void declare_card_keys(sb::Schema& card);   the card keys it reads (may be none)
// and a continuum law also
//   static constexpr const char* counterpart;          the lattice law of the same physics ("")
// The workbench includes no method: the methods call register_laws (LAMMPS's styles do the same
// through their generated style headers).
#pragma once

#include <string>
#include <type_traits>
#include <vector>

namespace sb {

class Schema;

enum class LawMethod { lattice, continuum };

struct LawDeclaration {
  LawMethod method = LawMethod::lattice;
  std::string name;
  std::string counterpart;                      // continuum law: the lattice law it pairs with
  void (*declare_card_keys)(Schema&) = nullptr; // the card keys the law reads
};

/// Adds a method's laws (called once per method, by its registry's static registrar).
bool register_laws(const std::vector<LawDeclaration>& laws);

/// Every law registered, in registration order (per method, the registry's order).
const std::vector<LawDeclaration>& registered_laws();

/// The names of one method's laws, in its registry's order.
std::vector<std::string> registered_law_names(LawMethod method);

namespace detail {
template <class Law, class = void> struct CounterpartOf {
  static std::string get() { return ""; }
};
template <class Law> struct CounterpartOf<Law, std::void_t<decltype(Law::counterpart)>> {
  static std::string get() { return Law::counterpart; }
};
} // namespace detail

/// The declarations of a registry's type list: law_declarations<Laws...>(method).
template <class... Laws> std::vector<LawDeclaration> law_declarations(LawMethod method) {
  return {LawDeclaration{method, Laws::name, detail::CounterpartOf<Laws>::get(),
                         &Laws::declare_card_keys}...};
}

} // namespace sb
