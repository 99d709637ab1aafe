"""Problems whose model is a Python function (DPM's convention: element-wise numpy code)."""

from collections.abc import Mapping

import numpy as np

from . import _dpem

Axis = _dpem.Axis


class Discrete:
    """A discrete input: a set of values (a gear, a mode, on/off).

    The forward simulation takes discrete inputs from the nearest grid node instead of
    interpolating them.
    """

    __slots__ = ("values",)

    def __init__(self, values):
        self.values = [float(v) for v in values]

    def __repr__(self):
        return "Discrete(%r)" % (self.values,)


class Stage:
    """What the model knows about the call: stage k of num_stages, step h, time t_k = k h.

    signals: whether the caller records signals (the forward run); a model that declares signals
    returns them as a 4th output then, and may skip computing them otherwise.
    size: the number of (x, u) pairs of the call. The pairs are `groups` groups of `group_size`
    consecutive pairs with the same state (pair p = g * group_size + i), the inputs running
    through the same combinations in every group, so x[i].reshape(groups, group_size) puts the
    states in rows. A model may use this (state-only terms once per row) or ignore it.
    nodes: with a Problem's `nodes` function, the values it returned for the pairs' states: a list
    of num_node_values arrays, one entry per pair (the group's value repeated); else None.
    """

    __slots__ = ("k", "h", "time", "num_stages", "signals", "size", "groups", "group_size",
                 "nodes")

    def __init__(self, k, h, time, num_stages, signals, size, groups, group_size, nodes=None):
        self.k = k
        self.h = h
        self.time = time
        self.num_stages = num_stages
        self.signals = signals
        self.size = size
        self.groups = groups
        self.group_size = group_size
        self.nodes = nodes

    @property
    def last(self):
        """True at the last stage (k == num_stages - 1)."""
        return self.k == self.num_stages - 1

    def __repr__(self):
        return ("Stage(k=%d of %d, h=%g, t=%g, %d pairs in %d groups, signals=%s)"
                % (self.k, self.num_stages, self.h, self.time, self.size, self.groups,
                   self.signals))


class Exogenous(tuple):
    """The exogenous values w_k of one stage: w[0], w["speed"], w.speed, or v, a = w."""

    __slots__ = ()
    _names = ()
    _index = {}

    def __new__(cls, values):
        return tuple.__new__(cls, values)

    def __getitem__(self, key):
        """A value by position or by name; KeyError listing the names for an unknown one."""
        if isinstance(key, str):
            try:
                key = self._index[key]
            except KeyError:
                raise KeyError("no exogenous value %r; the problem has %s"
                               % (key, ", ".join(self._names) or "none")) from None
        return tuple.__getitem__(self, key)

    def __getattr__(self, name):
        index = type(self)._index
        if name in index:
            return tuple.__getitem__(self, index[name])
        raise AttributeError("no exogenous value %r; the problem has %s"
                             % (name, ", ".join(self._names) or "none"))

    @property
    def names(self):
        """The names of the values, in order."""
        return self._names

    def as_dict(self):
        """The values by name."""
        return dict(zip(self._names, self))

    def __repr__(self):
        return "Exogenous(%s)" % ", ".join("%s=%g" % nv for nv in zip(self._names, self))


def _exogenous_type(names):
    return type("Exogenous", (Exogenous,),
                {"__slots__": (), "_names": tuple(names),
                 "_index": {n: i for i, n in enumerate(names)}})


def _named(value, what, make):
    """(name, item) pairs from a mapping or a sequence of pairs."""
    if isinstance(value, Mapping):
        items = list(value.items())
    else:
        try:
            items = [(n, v) for n, v in value]
        except (TypeError, ValueError):
            raise TypeError("%s: expected a dict of name -> axis" % what) from None
    if not items:
        raise ValueError("%s: at least one is needed" % what)
    return [(str(n), make(n, v)) for n, v in items]


def _state_axis(name, value):
    if isinstance(value, Axis):
        return value
    raise TypeError("states[%r]: expected a dpem.Axis (Axis.uniform(lo, hi, n) or "
                    "Axis.points(values)), got %s" % (name, type(value).__name__))


def _input_axis(name, value):
    if isinstance(value, Axis):
        return value, False
    if isinstance(value, Discrete):
        return Axis.points(value.values), True
    raise TypeError("inputs[%r]: expected a dpem.Axis (continuous) or dpem.Discrete(values), "
                    "got %s" % (name, type(value).__name__))


def _per_state(value, n, what):
    """A sequence of n floats (a bare number for one state)."""
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        a = a.reshape(1)
    if a.shape != (n,):
        raise ValueError("%s: expected %d value%s (one per state), got shape %s"
                         % (what, n, "" if n == 1 else "s", a.shape))
    return a


class Problem:
    """An optimal control problem whose model is a Python function.

        minimize  G_N(x_N) + sum_k g_k(x_k, u_k, w_k)
        subject to x_k+1 = f_k(x_k, u_k, w_k), x_k within the grid (and state_bounds),
                   x_N in final_box, x_0 = initial_state

    model(x, u, w, stage) is called once per stage and block of (x, u) pairs:
      x      list of arrays, one per state, one value per pair
      u      list of arrays, one per input, one value per pair
      w      the stage's exogenous values (w[0], w["speed"], w.speed, or unpacked)
      stage  a dpem.Stage (k, h, time, signals, size, ...)
    and returns (x_next, cost), (x_next, cost, feasible) or (x_next, cost, feasible, signals):
      x_next  a list of arrays, one per state (or one array for one state)
      cost    the stage cost g_k per pair (an array, or a scalar)
      feasible  a boolean mask (True where the pair respects the model's limits), or None
      signals a dict of arrays by name, for the names declared in `signals`, when stage.signals
    NaN or infinite next states or costs make a pair infeasible, as in C++. dpem interpolates the
    cost-to-go, minimizes, handles the boundary line or level set and simulates forward in C++.

    Arguments:
      states: dict name -> dpem.Axis, the state grid (the first state varies fastest in tables).
      inputs: dict name -> dpem.Axis (continuous) or dpem.Discrete(values).
      num_stages: N; taken from the length of the exogenous arrays when omitted.
      h: the step (s), passed to the model as stage.h.
      exogenous: dict name -> array of N values (cycle speed, acceleration, gear, ...).
      initial_state: x0, one value per state (continuous: need not be a grid node).
      final_box: (lower, upper), one value each per state (-inf / inf for none); None: the grid.
      terminal_cost: G_N as a function of the final states (a list of arrays, returning one value
        per entry; evaluated at the continuous next states of the last stage), or an array of
        the state grid's shape (interpolated like the cost-to-go). None: 0.
      state_bounds: (lower, upper) arrays of shape (N+1, n) ((N+1,) for one state): per-stage
        bounds on the states within the grid.
      signals: names of the signals the model returns when stage.signals is True.
      inverse: optional, for the boundary line: inverse(x_next, u, w, stage) -> x, the state from
        which each input reaches the target x_next (a list of floats), NaN where none does.
        Without it the solver inverts the model numerically (more model calls).
      nodes: optional, the state-only part of the model: nodes(x, w, stage) -> a list of
        num_node_values arrays, one value per state of x (x a list of arrays, one per state, one
        value per state of a block). Called once per stage and block of states (every grid node
        once per stage in the backward sweep, the reached state in the forward run); the model
        reads the values as stage.nodes, one array per value with one entry per pair. What depends
        on the state alone (a battery's OCV(SOC), R(SOC)) is then not recomputed for every input.
      num_node_values: how many arrays `nodes` returns.
      increment: optional, for one-state models whose next state at a stage is x + increment(u)
        whatever x (an SOC with a constant battery): increment(u, w, stage) -> (increment, cost)
        or (increment, cost, feasible), arrays with one value per input combination of u (a list
        of arrays, one per input), or None at a stage where the shift does not hold. The backward
        sweep then calls it once per stage instead of calling `model` for every block of pairs.
        It must give what `model` gives, with x_next = x + increment as that one addition: the
        results are then the same to the last bit.
      bound_tolerance: absolute tolerance of state_bounds and final_box.
    """

    def __init__(self, model, states, inputs, num_stages=None, h=1.0, exogenous=None,
                 initial_state=None, final_box=None, terminal_cost=None, state_bounds=None,
                 signals=(), inverse=None, bound_tolerance=1e-9, nodes=None, num_node_values=1,
                 increment=None):
        if not callable(model):
            raise TypeError("model: expected a function model(x, u, w, stage)")
        self.model = model
        self.states = _named(states, "states", _state_axis)
        self.inputs = _named(inputs, "inputs", _input_axis)
        self.exogenous = {}
        if exogenous is not None:
            if not isinstance(exogenous, Mapping):
                raise TypeError("exogenous: expected a dict name -> array (one value per stage)")
            for name, values in exogenous.items():
                a = np.asarray(values, dtype=float)
                if a.ndim != 1:
                    raise ValueError("exogenous[%r]: expected a 1-D array, got shape %s"
                                     % (name, a.shape))
                self.exogenous[str(name)] = a
        lengths = {len(a) for a in self.exogenous.values()}
        if num_stages is None:
            if len(lengths) != 1:
                raise ValueError("num_stages: give it, or exogenous arrays of one common length")
            num_stages = lengths.pop()
        self.num_stages = int(num_stages)
        for name, a in self.exogenous.items():
            if len(a) != self.num_stages:
                raise ValueError("exogenous[%r]: expected %d values (one per stage), got %d"
                                 % (name, self.num_stages, len(a)))
        self.h = float(h)
        n = len(self.states)
        if initial_state is None:
            raise ValueError("initial_state: give x0, one value per state")
        self.initial_state = _per_state(initial_state, n, "initial_state")
        self.final_box = None
        if final_box is not None:
            lower, upper = final_box
            self.final_box = (_per_state(-np.inf if lower is None else lower, n, "final_box lower"),
                              _per_state(np.inf if upper is None else upper, n, "final_box upper"))
        self.terminal_cost = terminal_cost
        self.state_bounds = state_bounds
        self.signals = [str(s) for s in signals]
        if inverse is not None and not callable(inverse):
            raise TypeError("inverse: expected a function inverse(x_next, u, w, stage)")
        self.inverse = inverse
        if nodes is not None and not callable(nodes):
            raise TypeError("nodes: expected a function nodes(x, w, stage)")
        self.nodes = nodes
        if increment is not None and not callable(increment):
            raise TypeError("increment: expected a function increment(u, w, stage)")
        if increment is not None and len(self.states) != 1:
            raise ValueError("increment: only for one-state models, got %d states"
                             % len(self.states))
        self.increment = increment
        self.num_node_values = int(num_node_values)
        if nodes is not None and self.num_node_values < 1:
            raise ValueError("num_node_values: expected >= 1, got %d" % self.num_node_values)
        self.bound_tolerance = float(bound_tolerance)

    @property
    def state_names(self):
        """The names of the states, in order."""
        return [n for n, _ in self.states]

    @property
    def input_names(self):
        """The names of the inputs, in order."""
        return [n for n, _ in self.inputs]

    def _build(self):
        p = _dpem.ModelProblem()
        for name, axis in self.states:
            p.add_state(name, axis)
        for name, (axis, discrete) in self.inputs:
            p.add_input(name, axis, discrete)
        p.set_stages(self.num_stages, self.h)
        names = list(self.exogenous)
        if names:
            p.set_exogenous(np.column_stack([self.exogenous[k] for k in names]), names)
        terminal = None
        if callable(self.terminal_cost):
            terminal = self.terminal_cost
        elif self.terminal_cost is not None:
            p.set_terminal_table(np.asarray(self.terminal_cost, dtype=float))
        p.set_model(self.model, self.inverse, terminal, self.signals, Stage, _exogenous_type(names))
        if self.nodes is not None:
            p.set_nodes(self.nodes, self.num_node_values)
        if self.increment is not None:
            p.set_increment(self.increment)
        if self.state_bounds is not None:
            lower, upper = self.state_bounds
            p.set_bounds(None if lower is None else np.asarray(lower, dtype=float),
                         None if upper is None else np.asarray(upper, dtype=float))
        if self.final_box is not None:
            p.set_final_box(self.final_box[0], self.final_box[1])
        p.set_initial_state(self.initial_state)
        p.set_bound_tolerance(self.bound_tolerance)
        return p

    def solve(self, progress=None, **options):
        """Solves the problem by DP; the same as dpem.solve(problem, **options)."""
        from ._result import Result
        return Result(self._build().solve(options, progress))

    def check_grid(self, max_pairs=None):
        """The grid check of the book's Appendix III (dp::CheckGrid) as a printable report: the
        smallest and largest one-step change of each state, the spacing that resolves it, and a
        warning when the grid is too coarse."""
        return self._build().check_grid(0 if max_pairs is None else int(max_pairs))

    def __repr__(self):
        return ("Problem(states=%s, inputs=%s, num_stages=%d, h=%g)"
                % (self.state_names, self.input_names, self.num_stages, self.h))
