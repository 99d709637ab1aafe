#include "mex_host.hpp"

#include "mx_values.hpp"
#include "octave_host.hpp"

#if defined(MATLAB_MEX_FILE) && defined(DPEM_MATLAB_UT)
// MATLAB's own Ctrl-C flag (libut): undocumented, but the only way a MEX function can notice it.
extern "C" bool utIsInterruptPending(void);
#endif

namespace dpem::dpm {

#if !defined(MATLAB_MEX_FILE)  // Octave

namespace {

struct CallArguments {
  int nargout;
  mxArray** out;
  int nargin;
  mxArray** in;
};

void CallUntrapped(void* data) {
  auto* a = static_cast<CallArguments*>(data);
  mexCallMATLAB(a->nargout, a->out, a->nargin, a->in, "feval");
}

}  // namespace

std::optional<std::string> CallFunction(int nargout, mxArray* out[], int nargin, mxArray* in[]) {
  CallArguments a{nargout, out, nargin, in};
  return octave_host::Catch(&CallUntrapped, &a);
}

void FlushOutput() { mexEvalString("fflush (stdout);"); }

bool InterruptPending() { return false; }

std::exception_ptr InterruptOf(std::exception_ptr e) {
  return octave_host::IsInterrupt(e) ? e : nullptr;
}

std::string HostErrorMessage(std::exception_ptr e) { return octave_host::ErrorMessage(e); }

#else  // MATLAB
std::optional<std::string> CallFunction(int nargout, mxArray* out[], int nargin, mxArray* in[]) {
  MxPtr exception(mexCallMATLABWithTrap(nargout, out, nargin, in, "feval"));
  if (!exception) return std::nullopt;
  std::string message = "unknown error";
  if (MxPtr m{mxGetProperty(exception.get(), 0, "message")}; m && mxIsChar(m.get())) {
    message = Text(m.get(), "message");
  }
  return message;
}

void FlushOutput() { mexEvalString("drawnow;"); }

bool InterruptPending() {
#if defined(DPEM_MATLAB_UT)
  return utIsInterruptPending();
#else
  return false;
#endif
}

std::exception_ptr InterruptOf(std::exception_ptr) { return nullptr; }

std::string HostErrorMessage(std::exception_ptr) { return {}; }

#endif

}  // namespace dpem::dpm
