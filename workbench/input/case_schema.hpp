// The declaration of every key a case file may hold (type, dimension, default, doc string).
#pragma once

#include "workbench/input/parameters.hpp"

namespace sb {

const Schema& case_schema();

} // namespace sb
