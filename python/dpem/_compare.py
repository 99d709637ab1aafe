"""DP against the causal controllers (rule-based, ECMS, adaptive ECMS, PMP) on one built-in
problem and cycle: `dpem.compare(...)` is `dpem compare ...` on the command line."""

import os
import tomllib

from . import _dpem
from ._builtin import as_builtin, check_points, load_cycle
from ._config import apply_config
from ._result import Result, _write_atomically


def controllers(problem=None, cycle=None):
    """The built-in controllers, as `dpem controllers` lists them: a list of dicts with name,
    description and needs (what it needs of a problem: a battery SOC, a fuel, an energy store,
    states, inputs, signals, an architecture). With a problem's name: only those that apply to it
    (on its default cycle, or `cycle`), in the order compare runs them. Two entries may share a
    name ("rule" for a parallel and for a series drivetrain); with a problem, the one that applies.
    """
    if problem is None:
        return [{"name": n, "description": d, "needs": needs}
                for n, d, needs in _dpem.controller_entries()]
    return [{"name": n, "description": d, "needs": needs}
            for n, d, needs in _dpem.controllers_for(problem, cycle or "")]


def default_controller_config():
    """Every built-in controller's parameters as a nested dict, one table per controller ([ecms],
    [shooting], [aecms], [pmp], [rule], [follower], [thermostat], [filter], [hysteresis],
    [cruise]); edit and pass as controller_config."""
    return tomllib.loads(_dpem.ControllerParameters().config_toml())


class Comparison:
    """What dpem.compare returns.

    summary   dict with the keys of `dpem compare --out`'s summary.json: problem, cycle,
              distance_km, soc_valuation, soc_value_kg_per_soc, soc_correction_efficiency and
              controllers (one dict per controller: summary.json's keys of `dpem solve` and name,
              gap_to_dp_percent, setup_time_s, run_time_s, note, details)
    results   dict name -> dpem.Result of each controller's run, in the order run: its
              trajectory as numpy arrays (states, inputs, signals with the controller's own
              columns such as the equivalence factor), its summary (that controller's entry of
              summary["controllers"]) and status ("infeasible" with a message when the
              controller did not complete the cycle)
    table     the table the command line prints
    comparison["ecms"] is results["ecms"]; iterating gives the names.
    """

    def __init__(self, summary, summary_json, table, runs, problem):
        self.summary = summary
        self.table = table
        self.results = {}
        for solved in runs:
            r = Result(solved)
            self.results[r.summary["name"]] = r
        self._summary_json = summary_json
        self._problem = problem

    @property
    def names(self):
        """The controllers' names, in the order they ran."""
        return list(self.results)

    @property
    def ok(self):
        """True when every controller completed the cycle."""
        return all(r.ok for r in self.results.values())

    def gap_to_dp_percent(self):
        """dict name -> 100 (F - F_dp) / F_dp, F the SOC-corrected fuel (NaN without DP)."""
        return {c["name"]: (float("nan") if c["gap_to_dp_percent"] is None
                            else c["gap_to_dp_percent"])
                for c in self.summary["controllers"]}

    def __getitem__(self, name):
        """The dpem.Result of the controller of that name; KeyError listing those that ran."""
        try:
            return self.results[name]
        except KeyError:
            raise KeyError("no controller %r in this comparison; ran: %s"
                           % (name, ", ".join(self.results))) from None

    def __iter__(self):
        return iter(self.results)

    def __len__(self):
        return len(self.results)

    def summary_json(self):
        """summary.json's text, as `dpem compare --out` writes it."""
        return self._summary_json

    def save(self, folder):
        """Writes summary.json, trajectory_NAME.csv of every completed run and engine_map.csv
        (problems with an engine) into `folder`, as `dpem compare --out FOLDER --no-plots`
        does; returns the paths written."""
        os.makedirs(folder, exist_ok=True)
        written = [_write_atomically(os.path.join(folder, "summary.json"), self._summary_json)]
        for name, r in self.results.items():
            csv = r.trajectory_csv()
            if csv is not None:
                written.append(_write_atomically(
                    os.path.join(folder, "trajectory_%s.csv" % name), csv))
        engine_map = self._problem.engine_map_csv()
        if engine_map is not None:
            written.append(_write_atomically(os.path.join(folder, "engine_map.csv"),
                                             engine_map))
        return written

    def __repr__(self):
        return "<dpem.Comparison %s on %s: %s>" % (self.summary["problem"],
                                                   self.summary["cycle"],
                                                   ", ".join(self.results))


def _names(controllers):
    if controllers is None:
        return []
    if isinstance(controllers, str):
        return [n.strip() for n in controllers.split(",") if n.strip()]
    names = list(controllers)
    for n in names:
        if not isinstance(n, str):
            raise TypeError("controllers: expected names (strings), got %s" % type(n).__name__)
    return names


def _training(train_cycles):
    if train_cycles is None:
        return []
    if isinstance(train_cycles, str):
        train_cycles = [c.strip() for c in train_cycles.split(",") if c.strip()]
    return [load_cycle(c) for c in train_cycles]


def compare(problem="parallel", cycle=None, controllers=None, config=None,
            controller_config=None, soc_correction="dp", state_points=None, input_points=None,
            boundary=None, interpolation=None, forward=None, threads=None, out=None,
            progress=None, train_cycles=None, **options):
    """Runs DP and the causal controllers on one built-in problem and cycle through the same
    forward simulator, as `dpem compare PROBLEM`; returns a dpem.Comparison.

    problem            a built-in problem's name or a dpem.BuiltinProblem
    cycle              a cycle's name (dpem.cycles()), a CSV or MAT path or a dpem.Cycle;
                       None: the config's `cycle`, else "nedc"
    controllers        names ("dp,ecms" or ["dp", "ecms"]); None: every controller that applies
                       (see dpem.controllers(problem))
    config             the problem's parameters: a TOML path, a dict, or a list of them
    controller_config  the controllers' parameters, likewise (`dpem controllers` prints them)
    soc_correction     "dp": value SOC deviations at DP's marginal value of SOC; "fixed": at the
                       problem's fixed efficiency (--soc-correction)
    state_points, input_points, boundary, interpolation, forward, threads and the solver
    options by keyword: DP's, as for dpem.solve
    out                a folder to write summary.json and the trajectory CSVs to
    progress           progress(done, total), called after each stage of DP's backward sweep
    train_cycles       the cycles the stochastic DP (`sdp`, when built with SuiteSparse) learns
                       its driver model from: names, CSV paths or dpem.Cycles ("udds,hwfet" or a
                       list); None: the compared cycle itself (--train-cycles)

    Bad input raises ValueError (dpem.ConfigError for parameters); a controller that does not
    complete the cycle is a result with status "infeasible", not an exception.
    """
    problem = as_builtin(problem, config, "compare")
    check_points(state_points, input_points)
    parameters = _dpem.ControllerParameters()
    apply_config(parameters, controller_config)
    opts = dict(options)
    opts.update(boundary=boundary, interpolation=interpolation, forward=forward, threads=threads)
    raw = problem._problem
    summary, text, table, runs = _dpem.compare(
        raw, problem.cycle_for(cycle), state_points or 0, input_points or 0, opts, _names(controllers),
        parameters, soc_correction, progress, _training(train_cycles))
    result = Comparison(summary, text, table, runs, raw)
    if out is not None:
        result.save(out)
    return result
