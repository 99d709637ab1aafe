#include "octave_host.hpp"

#if !defined(MATLAB_MEX_FILE)

#include <octave/interpreter.h>
#include <octave/quit.h>

namespace dpem::dpm::octave_host {

namespace {

void Recover() {
  if (octave::interpreter* interp = octave::interpreter::the_interpreter()) {
    interp->recover_from_exception();
  }
}

}  // namespace

std::optional<std::string> Catch(void (*fn)(void*), void* data) {
  try {
    fn(data);
  } catch (const octave::execution_exception& e) {
    Recover();
    return e.message();
  }
  return std::nullopt;
}

bool IsInterrupt(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const octave::interrupt_exception&) {
    return true;
  } catch (...) {
  }
  return false;
}

std::string ErrorMessage(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const octave::execution_exception& x) {
    Recover();
    return x.message();
  } catch (...) {
  }
  return {};
}

}  // namespace dpem::dpm::octave_host

#endif
