// dpem_dpm: dpem's solver behind the calling convention of ETH's DPM,
//
//   options = dpem_dpm();                                  % DPM's default options
//   [res, dyn] = dpem_dpm(@model, par, grd, prb, options);
//
// (dpm.m forwards dpm(...) here). Every failure, bad input and a model that errors alike, becomes
// an Octave error naming the field or the stage: no C++ exception leaves this file, so Octave
// keeps running.
#include <octave/oct.h>
#include <octave/ov-struct.h>
#include <octave/quit.h>

#include <chrono>
#include <memory>
#include <new>
#include <string>

#include "dpem/dp/solver.hpp"
#include "dpm_error.hpp"
#include "dpm_options.hpp"
#include "dpm_problem.hpp"
#include "dpm_result.hpp"
#include "octave_model.hpp"

namespace dpem::dpm {

namespace {

// DPM's Verbose prints the progress as text, its Waitbar shows a bar; Octave's command line has
// no window for the bar, so it is drawn in text on one line.
std::function<void(int, int)> Progress(bool verbose, bool waitbar) {
  if (waitbar) {
    return [](int done, int total) {
      const int width = 40;
      const int filled = total > 0 ? done * width / total : width;
      octave_stdout << "\rdpm: backward [" << std::string(filled, '#')
                    << std::string(width - filled, ' ') << "] " << done << "/" << total
                    << (done == total ? "\n" : "");
      octave_stdout.flush();
    };
  }
  if (verbose) {
    return [last = 0](int done, int total) mutable {
      const int decile = total > 0 ? done * 10 / total : 10;
      if (decile == last) return;
      last = decile;
      octave_stdout << "dpm: backward sweep " << decile * 10 << " % (stage " << done << " of "
                    << total << ")\n";
      octave_stdout.flush();
    };
  }
  return {};
}

octave_value_list Run(const octave_value_list& args, int nargout) {
  if (args.length() == 0) return octave_value(DefaultOptions());
  if (args.length() != 5) {
    throw DpmError("expected dpm(@model, par, grd, prb, options) or dpm(), got " +
                   std::to_string(args.length()) +
                   " arguments (DPM's forward-only calls with dyn are not supported)");
  }
  const octave_value& function = args(0);
  if (!function.is_function_handle() && !function.is_string() && !function.is_inline_function()) {
    throw DpmError("model: expected a function handle (@model) or a function name, got a " +
                   function.class_name());
  }
  DpmOptions options = ParseOptions(args(4));
  dp::Problem problem = ParseProblem(args(2), args(3), options);
  auto model = std::make_shared<OctaveModel>(function, args(1), problem.grid.dims(),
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
        warning_with_id("dpem:dpm:final", "dpm: %s", solution.message.c_str());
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
    octave_stdout << "dpm: " << dp::ToString(solution.status) << ", cost " << solution.cost << ", "
                  << seconds << " s (" << model->statistics().seconds << " s in the model)\n";
  }
  octave_value_list out;
  out(0) = ResultStruct(problem, solution, *model, seconds);
  if (nargout > 1) out(1) = DynStruct(problem, solution);
  return out;
}

}  // namespace

}  // namespace dpem::dpm

DEFUN_DLD(dpem_dpm, args, nargout,
          "-*- texinfo -*-\n"
          "@deftypefn  {} {@var{options} =} dpem_dpm ()\n"
          "@deftypefnx {} {[@var{res}, @var{dyn}] =} dpem_dpm (@var{model}, @var{par}, "
          "@var{grd}, @var{prb}, @var{options})\n"
          "dpem's dynamic programming with the calling convention of ETH's DPM; call it as "
          "@code{dpm} through dpm.m.  See the README section \"From MATLAB/Octave\".\n"
          "@end deftypefn") {
  std::string failure;
  octave_value_list out;
  try {
    out = dpem::dpm::Run(args, nargout);
  } catch (const octave::interrupt_exception&) {
    throw;  // Ctrl-C: Octave's own handling
  } catch (const octave::execution_exception&) {
    throw;  // already an Octave error (raised by Octave's own value conversions)
  } catch (const std::bad_alloc&) {
    failure = "dpm: out of memory";
  } catch (const std::exception& e) {
    failure = std::string("dpm: ") + e.what();
  } catch (...) {
    failure = "dpm: unknown error";
  }
  if (!failure.empty()) error_with_id("dpem:dpm", "%s", failure.c_str());
  return out;
}
