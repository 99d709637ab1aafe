// The one error type of the dpm front end: a message that already names what is wrong (the
// field, the option, the stage), turned into an Octave or MATLAB error (mexErrMsgIdAndTxt) at
// the MEX function's boundary, so that bad input never takes the host down.
#pragma once

#include <stdexcept>
#include <string>

namespace dpem::dpm {

class DpmError : public std::runtime_error {
 public:
  explicit DpmError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace dpem::dpm
