// A bad option, file or folder, found before anything runs: its message names what and where,
// and the program exits with Exit::BadInput (exit_code.h).
#pragma once

#include <stdexcept>

namespace quad {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quad
