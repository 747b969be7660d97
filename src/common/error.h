#pragma once
// Errors that reach the user. Every one names what was wrong (file, key, flag, value, range) so
// that the command line can print it as it is and exit non-zero.

#include <stdexcept>
#include <string>

namespace lipwalk {

// Bad input from the user: a flag, a configuration key, a file. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something failed while running (a model that does not load, an unwritable output). Exit code 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lipwalk
