#pragma once
// A file or folder the user named cannot be written: bad input (exit 2), not an internal error.
#include <stdexcept>

namespace fibtree::cli {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace fibtree::cli
