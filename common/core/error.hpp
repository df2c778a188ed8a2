#pragma once
/// \file
/// Error types shared by every stage.
///
/// Convention: an InputError's message is one line that names what is at fault (file and
/// line, case-file key, component, triangle) and why; executables print it prefixed with
/// their own name and exit with status 1, leaving no output file behind.

#include <stdexcept>
#include <string>

namespace cartwheel {

/// Something the user handed us is wrong: a file, a case-file key, a command-line option.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace cartwheel
