// The continuum's constitutive laws, registered by their case-file name. The solver keeps one
// BodyMaterial per body (the law's parameters and the state of every quadrature point of that
// body) and dispatches once per cell batch with std::visit, so the time loop names no concrete
// law and each law's point routine is inlined into its own instantiation of the cell kernel.
// A new law: write law_<name>.hpp (see law_common.hpp) and add it to ContinuumLaws below.
#pragma once

#include "continuum/law_brittle.hpp"
#include "continuum/law_elastic.hpp"
#include "continuum/law_eos_j2.hpp"
#include "continuum/law_rock.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/law_catalog.hpp"
#include "workbench/input/scene.hpp"

#include <string>
#include <variant>
#include <vector>

namespace sb::continuum {

/// A law with the history of every quadrature point of its body (empty for stateless laws).
template <class Law> struct LawWithStates {
  using LawType = Law;
  Law law;
  std::vector<typename Law::State> states; // [local cell index * n_q + q]
};

template <class... Laws> struct LawList {
  using Material = std::variant<LawWithStates<Laws>...>;

  static std::vector<std::string> names() { return {Laws::name...}; }

  /// What the input layer learns of each law (law_catalog.hpp): its name, counterpart, card keys.
  static std::vector<sb::LawDeclaration> declarations(sb::LawMethod method) {
    return sb::law_declarations<Laws...>(method);
  }

  static Material make(const sb::Body& body, const LawContext& ctx) {
    Material m;
    bool found = false;
    auto try_one = [&](auto tag) {
      using Law = decltype(tag);
      if (!found && body.continuum_law == Law::name) {
        m = LawWithStates<Law>{Law::from_body(body, ctx), {}};
        found = true;
      }
    };
    (try_one(Laws{}), ...);
    if (!found) {
      std::string known;
      for (const auto& n : names())
        known += (known.empty() ? "" : ", ") + n;
      throw sb::InputError("body '" + body.name + "': unknown continuum_law '" +
                           body.continuum_law + "' (known: " + known + ")");
    }
    return m;
  }
};

using ContinuumLaws = LawList<ElasticLaw, BrittleLaw, EosJ2Law, RockLaw, RockRateLaw>;
using BodyMaterial = ContinuumLaws::Material;

} // namespace sb::continuum
