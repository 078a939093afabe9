#include "continuum/law_registry.hpp"

namespace sb::continuum {
namespace {
// The continuum's laws, announced to the input layer before main() runs (as the lattice's are,
// lattice/law_registry.cpp): the case schema's names, the pairs and the card's keys.
[[maybe_unused]] const bool registered =
    sb::register_laws(ContinuumLaws::declarations(sb::LawMethod::continuum));
} // namespace
} // namespace sb::continuum
