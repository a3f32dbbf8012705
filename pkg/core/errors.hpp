// SPDX-License-Identifier: MIT
// errors.hpp: the exception raised for invalid user input; its message names the field and the
// value.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace capnmm {

/// Invalid user input. The CLI maps it to exit code 2, the Python module to ValueError.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

/// Builds an InputError message "field: problem (value)" from streamable parts.
template <class... Parts>
InputError inputError(const Parts&... parts) {
  std::ostringstream os;
  (os << ... << parts);
  return InputError(os.str());
}

}  // namespace capnmm
