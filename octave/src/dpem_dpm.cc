// dpem_dpm: dpem's solver behind the calling convention of ETH's DPM,
//
//   options = dpem_dpm();                                  % DPM's default options
//   [res, dyn] = dpem_dpm(@model, par, grd, prb, options);
//
// (dpm.m forwards dpm(...) here). A MEX function on the MEX C API (mex.h) only, so that the one
// source builds for Octave (mkoctfile --mex: dpem_dpm.mex, what the tests run) and for MATLAB
// (mex or matlab_add_mex: dpem_dpm.mexa64, not tested here); the little that differs is in
// mex_host.cc. Every failure, bad input and a model that errors alike, becomes an error naming
// the field or the stage, raised with mexErrMsgIdAndTxt once every C++ object of the solve is
// destroyed: no C++ exception leaves Run, since MATLAB's mexErrMsgIdAndTxt jumps over C++
// frames, so Octave and MATLAB keep running. The messages do not name the function: Octave
// prefixes "dpem_dpm: " to the MEX file's errors and warnings, MATLAB says "Error using dpem_dpm".
#include <mex.h>

#include <chrono>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>

#include "dpem/dp/solver.hpp"
#include "dpm_error.hpp"
#include "dpm_options.hpp"
#include "dpm_problem.hpp"
#include "dpm_result.hpp"
#include "function_model.hpp"
#include "mex_host.hpp"
#include "mx_values.hpp"

namespace dpem::dpm {

namespace {

// DPM's Verbose prints the progress as text, its Waitbar shows a bar; a command line has no
// window for the bar, so it is drawn in text on one line.
std::function<void(int, int)> Progress(bool verbose, bool waitbar) {
  if (waitbar) {
    return [](int done, int total) {
      const int width = 40;
      const int filled = total > 0 ? done * width / total : width;
      mexPrintf("\rdpm: backward [%s%s] %d/%d%s",
                std::string(static_cast<std::size_t>(filled), '#').c_str(),
                std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total,
                done == total ? "\n" : "");
      FlushOutput();
    };
  }
  if (verbose) {
    return [last = 0](int done, int total) mutable {
      const int decile = total > 0 ? done * 10 / total : 10;
      if (decile == last) return;
      last = decile;
      mexPrintf("dpm: backward sweep %d %% (stage %d of %d)\n", decile * 10, done, total);
      FlushOutput();
    };
  }
  return {};
}

void Solve(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs == 0) {
    plhs[0] = DefaultOptions().release();
    return;
  }
  if (nrhs != 5) {
    throw DpmError("expected dpm(@model, par, grd, prb, options) or dpm(), got " +
                   std::to_string(nrhs) +
                   " arguments (DPM's forward-only calls with dyn are not supported)");
  }
  const mxArray* function = prhs[0];
  if (!mxIsFunctionHandle(function) && !mxIsChar(function) && !mxIsClass(function, "inline")) {
    throw DpmError("model: expected a function handle (@model) or a function name, got a " +
                   ClassName(function));
  }
  DpmOptions options = ParseOptions(prhs[4]);
  dp::Problem problem = ParseProblem(prhs[2], prhs[3], options);
  auto model = std::make_shared<FunctionModel>(function, prhs[1], problem.grid.dims(),
                                               problem.inputs.dims(), problem.num_stages);
  model->Probe(problem);
  problem.model = model;
  options.solver.progress = Progress(options.verbose, options.waitbar);

  const auto start = std::chrono::steady_clock::now();
  const dp::Solution solution = dp::Solve(problem, options.solver);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  switch (solution.status) {
    case dp::Status::kOptimal:
      break;
    case dp::Status::kFinalConstraintViolated:
      if (options.warnings) {
        mexWarnMsgIdAndTxt("dpem:dpm:final", "%s", solution.message.c_str());
      }
      break;
    case dp::Status::kInfeasible:
      // The solver counts stages from 0, dpm's messages from 1 as DPM does: say which.
      throw DpmError("infeasible (stages counted from 0 here): " + solution.message);
    case dp::Status::kInvalidInput:
    case dp::Status::kTooLarge:
      throw DpmError(solution.message);
  }
  if (options.verbose) {
    mexPrintf("dpm: %s, cost %s, %s s (%s s in the model)\n", dp::ToString(solution.status),
              Number(solution.cost).c_str(), Number(seconds).c_str(),
              Number(model->statistics().seconds).c_str());
  }
  // Both built before either is handed on, so that an error leaves plhs untouched.
  MxPtr res = ResultStruct(problem, solution, *model, seconds);
  MxPtr dyn = nlhs > 1 ? DynStruct(problem, solution) : nullptr;
  plhs[0] = res.release();
  if (dyn) plhs[1] = dyn.release();
}

// The solve with every exception caught: null, or the error message in mxMalloc'd memory
// (freed by Octave or MATLAB with the MEX function's other allocations once the error is
// raised). Every C++ object of the solve is gone when this returns. `interrupt` receives
// Octave's Ctrl-C, to be raised again by the caller.
char* Run(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[],
          std::exception_ptr& interrupt) {
  std::string failure;
  try {
    Solve(nlhs, plhs, nrhs, prhs);
    return nullptr;
  } catch (const DpmError& e) {
    failure = e.what();
  } catch (const std::bad_alloc&) {
    failure = "out of memory";
  } catch (...) {
    // Octave's own exceptions (its Ctrl-C; an error raised inside an mx function) first: Octave's
    // interrupt and error types derive from std::exception too.
    const std::exception_ptr e = std::current_exception();
    interrupt = InterruptOf(e);
    if (interrupt) return nullptr;
    failure = HostErrorMessage(e);
    if (failure.empty()) {
      try {
        std::rethrow_exception(e);
      } catch (const std::exception& x) {
        failure = x.what();
      } catch (...) {
        failure = "unknown error";
      }
    }
  }
  char* message = static_cast<char*>(mxMalloc(failure.size() + 1));
  if (message == nullptr) {
    static char out_of_memory[] = "out of memory";
    return out_of_memory;
  }
  std::memcpy(message, failure.c_str(), failure.size() + 1);
  return message;
}

}  // namespace

}  // namespace dpem::dpm

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  char* failure = nullptr;
  {
    std::exception_ptr interrupt;
    failure = dpem::dpm::Run(nlhs, plhs, nrhs, prhs, interrupt);
    // Octave only: its Ctrl-C goes on as Octave's own, the way Octave unwinds MEX functions.
    if (interrupt) std::rethrow_exception(interrupt);
  }
  // Last, with no C++ object left to destroy: MATLAB's mexErrMsgIdAndTxt does not return.
  if (failure != nullptr) mexErrMsgIdAndTxt("dpem:dpm", "%s", failure);
}
