// What the MEX API leaves to the host, Octave or MATLAB: the few lines that differ between them,
// all in mex_host.cc behind MATLAB_MEX_FILE (which MATLAB's mex and matlab_add_mex define and
// mkoctfile --mex does not), with Octave's C++ side in octave_host.cc. Everything else of the
// front end is the MEX API alone, the same code under both.
#pragma once

#include <mex.h>

#include <exception>
#include <optional>
#include <string>

namespace dpem::dpm {

// feval(in[0], in[1], ...) with `nargout` outputs into out[] (each null or an array the caller
// owns). An error in the called function comes back as its message, the host left ready for the
// next call, rather than as a jump out of the MEX function.
//
// MATLAB: mexCallMATLABWithTrap, whose MException carries the message. Octave (7.3):
// mexCallMATLABWithTrap keeps only "function call <feval> failed", so the call is made untrapped
// and Octave's error, a C++ exception there, is caught around it.
std::optional<std::string> CallFunction(int nargout, mxArray* out[], int nargin, mxArray* in[]);

// Makes what mexPrintf wrote visible now (a progress line ends in "\r"): Octave's fflush(stdout),
// MATLAB's drawnow.
void FlushOutput();

// Ctrl-C, between the model's calls. MATLAB: utIsInterruptPending (undocumented, in libut; only
// where CMake found it, DPEM_MATLAB_UT). Octave raises its interrupt as an exception inside the
// model's call, which the MEX function passes on (see InterruptOf); here always false.
bool InterruptPending();

// Octave's interrupt exception, if `e` is one, to be raised again once the solve has unwound,
// so that Ctrl-C in Octave stays Octave's own (no error message). Null otherwise, and always
// under MATLAB.
std::exception_ptr InterruptOf(std::exception_ptr e);

// The message of an error of the host's own (Octave's execution_exception, raised by an mx
// function out of memory, for instance), the interpreter reset for the next command; empty when
// `e` is not one.
std::string HostErrorMessage(std::exception_ptr e);

}  // namespace dpem::dpm
