// The declaration of every key a case file may hold (type, dimension, default, doc string).
#pragma once

#include "workbench/input/parameters.hpp"

#include <string>
#include <vector>

namespace sb {

const Schema& case_schema();

/// Throws InputError naming the file and `key` for the first of `names` that is not one of the
/// case's `bodies`.
void require_case_bodies(const ParameterTable& table, const std::string& key,
                         const std::vector<std::string>& names,
                         const std::vector<std::string>& bodies);

} // namespace sb
