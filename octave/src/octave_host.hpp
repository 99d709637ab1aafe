// The Octave side of mex_host.cc, in a file of its own because Octave's C++ headers (its
// exception types, its interpreter) cannot be included together with mex.h, which declares
// mxArray differently. Compiled empty for MATLAB (MATLAB_MEX_FILE, which mex and matlab_add_mex
// define and mkoctfile --mex does not).
#pragma once

#include <exception>
#include <optional>
#include <string>

namespace dpem::dpm::octave_host {

// Runs fn(data); an Octave error it raises comes back as its message, with the interpreter reset
// as Octave's own top level would (the interrupt state, the error buffers).
std::optional<std::string> Catch(void (*fn)(void*), void* data);

// Whether `e` is Octave's Ctrl-C (octave::interrupt_exception).
bool IsInterrupt(std::exception_ptr e);

// The message of Octave's error `e` (octave::execution_exception), the interpreter reset; empty
// when `e` is not one.
std::string ErrorMessage(std::exception_ptr e);

}  // namespace dpem::dpm::octave_host
