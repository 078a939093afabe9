// The one error type for bad input: the CLI prints what() as a single line and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace sb {

/// Bad input: a message of one line naming file, key, value and what was expected.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A run that cannot go on (instability, non-finite state): says where and why.
class RunError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace sb
