"""Plots of dpem results with matplotlib: SOC trajectories, engine operating points on the engine
map, the cost-to-go as a heat map. Each function draws into `ax` (a new figure when None) and
returns the axes; compare_folder draws the figure files of a `dpem compare` folder, with the
same module (dpem.compare_plots) that the command line runs."""

import numpy as np


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots()
    return ax


def _label(result, i):
    if result.summary:
        s = result.summary
        return "%s, %s: %.3g l/100 km" % (s.get("controller", "dp"), s["cycle"],
                                          s["fuel_l_per_100km"])
    return "result %d: cost %.6g" % (i + 1, result.cost)


def soc(results, labels=None, state=None, ax=None):
    """The state of charge (or another state) over time, one line per result.

    results: a dpem.Result or a list of them; labels: one per result (default: the controller,
    cycle and fuel); state: the state's name (default "soc", else the first state).
    """
    ax = _axes(ax)
    if not isinstance(results, (list, tuple)):
        results = [results]
    for i, r in enumerate(results):
        name = state or ("soc" if "soc" in r.states else r.state_names[0])
        label = labels[i] if labels is not None else _label(r, i)
        ax.plot(r.time, r.states[name], label=label)
        ax.set_ylabel(name)
    ax.set_xlabel("time (s)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def engine_operating_points(result, engine_map=None, ax=None, levels=None, speed_unit="rpm"):
    """The engine's operating points (the signals engine_speed and engine_torque where the engine
    runs) over its efficiency map, with the full-load curve.

    engine_map: a dict with speed (rad/s), torque (N m), efficiency (torque x speed) and
    optionally max_torque (per speed), as dpem.BuiltinProblem.engine_map() returns; by default the
    map of the result's built-in problem (None for a Python model: only the points are drawn).
    speed_unit: "rpm" or "rad/s".
    """
    ax = _axes(ax)
    scale = 30.0 / np.pi if speed_unit == "rpm" else 1.0
    if engine_map is None:
        engine_map = result._solved.engine_map(60, 50)
    if engine_map is not None:
        w = np.asarray(engine_map["speed"]) * scale
        t = np.asarray(engine_map["torque"])
        eta = np.asarray(engine_map["efficiency"])
        finite = eta[np.isfinite(eta)]
        if levels is None and finite.size:
            levels = np.linspace(max(0.0, finite.min()), finite.max(), 12)
        cs = ax.contourf(w, t, eta, levels=levels, cmap="viridis", alpha=0.8)
        ax.figure.colorbar(cs, ax=ax, label="engine efficiency")
        if "max_torque" in engine_map:
            ax.plot(w, engine_map["max_torque"], "k-", lw=1.5, label="full load")
            # Room above the full-load curve, so that it shows when it is flat.
            ax.set_ylim(0.0, 1.08 * float(np.nanmax(engine_map["max_torque"])))
    for name in ("engine_speed", "engine_torque"):
        if name not in result.signals:
            raise ValueError("engine_operating_points: the result has no signal %r (signals: %s)"
                             % (name, ", ".join(result.signal_names)))
    speed = result.signals["engine_speed"]
    torque = result.signals["engine_torque"]
    running = (speed > 0) & (torque > 0)
    ax.plot(speed[running] * scale, torque[running], "r.", ms=4,
            label="operating points (%d stages)" % int(running.sum()))
    ax.set_xlabel("engine speed (%s)" % speed_unit)
    ax.set_ylabel("engine torque (N m)")
    ax.legend(loc="lower right")
    return ax


def cost_to_go(result, stage=None, ax=None, trajectory=True, cmap="magma"):
    """The cost-to-go as a heat map (needs stored tables: solve with store_cost_to_go=True or
    forward="reoptimize").

    One state: J_k(x) over time and state for all stages (or the stages in `stage`, a range),
    with the optimal trajectory and the boundary lines when present. Two states: J_k over both
    states at stage `stage` (default 0), with the trajectory's states. Infeasible nodes are blank.
    """
    ax = _axes(ax)
    if not result.has_cost_to_go:
        raise ValueError("cost_to_go: the result holds no cost-to-go tables; solve with "
                         "store_cost_to_go=True (or forward='reoptimize')")
    n = len(result.state_names)
    if n == 1:
        stages = range(result.num_stages + 1) if stage is None else (
            range(stage, stage + 1) if isinstance(stage, int) else stage)
        stages = list(stages)
        values = np.array([result.cost_to_go(k) for k in stages])
        points = np.array([result.stage_points(k)[0] for k in stages])
        values = np.where(np.isfinite(values), values, np.nan)
        times = np.asarray(stages, dtype=float) * result.step
        t2 = np.repeat(times[:, None], points.shape[1], axis=1)
        mesh = ax.pcolormesh(t2, points, np.ma.masked_invalid(values), shading="nearest",
                             cmap=cmap)
        ax.figure.colorbar(mesh, ax=ax, label="cost-to-go")
        name = result.state_names[0]
        if trajectory and result.ok:
            ax.plot(result.time, result.states[name], "c-", lw=1.2, label="optimal " + name)
        lines = result.boundary_lines
        if lines is not None:
            t = np.arange(len(lines["lower"])) * result.step
            ax.plot(t, lines["lower"], "w--", lw=0.8, label="boundary lines")
            ax.plot(t, lines["upper"], "w--", lw=0.8)
        ax.set_xlabel("time (s)")
        ax.set_ylabel(name)
        if trajectory or lines is not None:
            ax.legend(loc="upper right")
        return ax
    if n == 2:
        k = 0 if stage is None else int(stage)
        values = result.cost_to_go(k)
        points = result.stage_points(k)
        mesh = ax.pcolormesh(points[0], points[1],
                             np.ma.masked_invalid(np.where(np.isfinite(values), values, np.nan)).T,
                             shading="nearest", cmap=cmap)
        ax.figure.colorbar(mesh, ax=ax, label="cost-to-go at stage %d" % k)
        if trajectory and result.ok:
            a, b = result.state_names
            ax.plot(result.states[a], result.states[b], "c.-", lw=0.8, ms=3,
                    label="optimal trajectory")
            ax.plot(result.states[a][k], result.states[b][k], "co", ms=8)
            ax.legend(loc="upper right")
        ax.set_xlabel(result.state_names[0])
        ax.set_ylabel(result.state_names[1])
        return ax
    raise ValueError("cost_to_go: heat maps are for one or two states; the result has %d" % n)


def signals(results, names, labels=None, axes=None):
    """Named trajectories (states, inputs or signals) of several results, one panel per name."""
    import matplotlib.pyplot as plt
    if not isinstance(results, (list, tuple)):
        results = [results]
    if axes is None:
        _, axes = plt.subplots(len(names), 1, sharex=True, squeeze=False,
                               figsize=(8, 2.2 * len(names)))
        axes = axes[:, 0]
    for ax, name in zip(axes, names):
        for i, r in enumerate(results):
            values = r[name]
            t = r.time if len(values) == len(r.time) else r.time[:-1]
            ax.plot(t, values, label=labels[i] if labels is not None else _label(r, i))
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    axes[0].legend()
    return axes


def compare_folder(directory):
    """The figures of a comparison's folder (`dpem compare --out DIR`):
    soc.png/.svg and, with engine_map.csv, engine_points.png/.svg, written into `directory` as
    the command line writes them. Returns the stems written; ValueError when no controller
    completed."""
    from . import compare_plots
    return compare_plots.plot_folder(str(directory))
