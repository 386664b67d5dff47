// A malformed request: a command line or a front end's arguments that cannot be read
// (an unknown option, a value that is not a number). The CLI's dispatcher prints it
// with a pointer to --help and exits with kExitUsage (cli/command.hpp); a failure
// report names it "usage" (results/result_dir.hpp).
#pragma once

#include <stdexcept>

namespace hdisim {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hdisim
