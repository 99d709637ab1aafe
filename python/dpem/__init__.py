"""dpem: optimal energy management of vehicle propulsion systems by dynamic programming.

The method of Guzzella & Sciarretta, *Vehicle Propulsion Systems*, with a C++ solver:

    import dpem
    r = dpem.solve("parallel", cycle="nedc")          # a built-in problem, as `dpem solve`
    r.summary["fuel_l_per_100km"], r["soc"], r.signals["engine_torque"]

    p = dpem.Problem(model, states={"soc": dpem.Axis.uniform(0.4, 0.6, 201)},
                     inputs={"u": dpem.Axis.uniform(-1, 1, 41)}, exogenous={...},
                     initial_state=[0.5], final_box=([0.5], [0.6]))
    r = dpem.solve(p, boundary="line")                 # a model written in Python

    c = dpem.compare("parallel", cycle="nedc")        # DP against the controllers, as
    c.summary, c["ecms"].states["soc"]                 # `dpem compare`

See python/README.md for the tutorial and dpem.plot for the plots.
"""

from . import _dpem

__version__ = _dpem.__version__  # the CMake project's version (CMakeLists.txt)
from ._builtin import (BuiltinProblem, Cycle, cycles, default_config, info, load_cycle,
                       problems)
from ._builtin import as_builtin as _as_builtin
from ._compare import Comparison, compare, controllers, default_controller_config
from ._config import dict_to_toml
from ._problem import Axis, Discrete, Exogenous, Problem, Stage
from ._result import Result
from ._sweep import sweep

ConfigError = _dpem.ConfigError
ConfigError.__doc__ = ("Bad parameters: an unknown key, a wrong type or a value out of range "
                       "(a ValueError, with the command line's message).")
RunError = _dpem.RunError
RunError.__doc__ = ("A bad run or sweep file: a key the problem does not have, an empty range "
                    "(a ValueError, with the command line's message).")
DataError = _dpem.DataError
DataError.__doc__ = ("A bad data file or cycle: a missing file, a bad column or sample (a "
                     "ValueError, with the command line's message).")

__all__ = [
    "__version__", "Axis", "BuiltinProblem", "Comparison", "ConfigError", "Cycle", "DataError",
    "Discrete", "RunError", "sweep",
    "Exogenous", "Problem", "Result", "Stage", "compare", "controllers", "cycles",
    "data_directory", "data_file", "default_config", "default_controller_config",
    "dict_to_toml", "info", "load_cycle", "load_problem", "problems", "solve",
]


def data_directory():
    """Where reference data is read from: $DPEM_DATA_DIR when set, else a folder found relative
    to this module (PREFIX/share/dpem/data, or ../shared/data beside the checkout of its build
    tree), else the folder the build was configured with (the same rule as the C++ code)."""
    return _dpem.data_directory()


def data_file(relative):
    """A file of the reference data directory, e.g. data_file("cycles/ftp75.csv")."""
    return _dpem.data_file(relative)


def load_problem(name, config=None):
    """A built-in problem ("parallel", ...) with its reference parameters and optional config
    (a TOML path, a dict of TOML keys, or a list of them); see dpem.BuiltinProblem."""
    return BuiltinProblem(name, config)


def solve(problem, cycle=None, config=None, state_points=None, input_points=None,
          boundary=None, interpolation=None, forward=None, threads=None, auto_grid=None,
          out=None, progress=None, **options):
    """Solves a problem by DP and returns a dpem.Result.

    problem: a built-in problem's name ("parallel"), a dpem.BuiltinProblem, or a dpem.Problem
    (a model written in Python).

    For built-in problems the arguments mirror `dpem solve PROBLEM`:
      cycle          a cycle's name (dpem.cycles(): "nedc", "udds", ...), "data:cycles/x.csv",
                     a CSV or MAT path, or a dpem.Cycle; default: the config's `cycle`, else nedc
      config         a TOML path, a dict of the same keys, or a list of them
      state_points, input_points   grid points of the main state and input (default: the
                     problem's)
      auto_grid      refine the grids until the cost changes by less than this (relative)
      out            a folder to write summary.json and trajectory.csv to
    Solver options, for both kinds (None keeps the default):
      boundary       "none", "line" or "levelset"
      interpolation  "linear" or "nearest"
      forward        "reoptimize" (the default) or "interpolate"
      threads        threads of the backward sweep; 0 all cores (built-in default); Python models
                     default to 1 (the model runs under the GIL; results are the same for any count)
      progress       a function progress(done, total) called after each stage
    and, by keyword: infeasible_cost, store_cost_to_go, block_pairs, implementation ("set" or
    "scalar"), line_tolerance, line_max_iterations, respace_between_lines, memory_limit_bytes,
    min_pairs_per_thread, fast_paths, exact_final_stages (0 to 3, default 2: the last stages by
    exact enumeration, so the run lands in the final box whenever some input sequence does),
    final_constraint ("continuous", the default, or "nodes" as DPM), maximize (False),
    checkpoint (a file the backward sweep is saved to every checkpoint_every stages), resume
    (True: continue from that file's stage, with the same result), checkpoint_key (for a Python
    model: what defines it, part of the checkpoint's fingerprint).

    Bad input raises (ValueError, dpem.ConfigError, dpem.DataError); an infeasible problem is a
    result with status "infeasible" and a message, a run that ends outside the final box one with
    status "final_constraint_violated" (never "optimal"). An exception raised inside a Python model
    stops the solve and propagates unchanged.
    """
    common = dict(boundary=boundary, interpolation=interpolation, forward=forward,
                  threads=threads, progress=progress)
    if isinstance(problem, Problem):
        builtin_only = dict(cycle=cycle, config=config, state_points=state_points,
                            input_points=input_points, auto_grid=auto_grid, out=out)
        given = [k for k, v in builtin_only.items() if v is not None]
        if given:
            raise TypeError("solve: %s only apply to built-in problems; a dpem.Problem carries "
                            "its own grids and data" % ", ".join(given))
        progress = common.pop("progress")
        common.update(options)
        return problem.solve(progress=progress, **common)
    problem = _as_builtin(problem, config, "solve", "a built-in problem's name, a "
                         "dpem.BuiltinProblem or a dpem.Problem")
    return problem.solve(cycle=cycle, state_points=state_points,
                         input_points=input_points, auto_grid=auto_grid, out=out, **common,
                         **options)

