#include "workbench/input/law_catalog.hpp"

#include <stdexcept>

namespace sb {
namespace {
std::vector<LawDeclaration>& catalog() {
  static std::vector<LawDeclaration> laws; // filled during static initialisation, read after
  return laws;
}
} // namespace

bool register_laws(const std::vector<LawDeclaration>& laws) {
  for (const auto& law : laws) {
    for (const auto& known : catalog())
      if (known.method == law.method && known.name == law.name)
        throw std::logic_error("register_laws: law '" + law.name + "' registered twice");
    catalog().push_back(law);
  }
  return true;
}

const std::vector<LawDeclaration>& registered_laws() {
  return catalog();
}

std::vector<std::string> registered_law_names(LawMethod method) {
  std::vector<std::string> names;
  for (const auto& law : catalog())
    if (law.method == method) names.push_back(law.name);
  return names;
}

} // namespace sb
