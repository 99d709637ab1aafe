#!/usr/bin/env python3
"""Plots of a `dpem compare` run, from the files it wrote to DIR:

  soc.png / soc.svg                    the cycle speed and every controller's SOC over time
  engine_points.png / engine_points.svg each controller's engine operating points over the
                                        engine's efficiency map (needs engine_map.csv)

The one module that draws a comparison's figures: `dpem compare` runs this file as a script
(python3 .../dpem/compare_plots.py DIR, found beside its binary or through the Python path), and
Python calls it as dpem.plot.compare_folder(DIR). It imports nothing of dpem (not the compiled
extension), so the command line can run it with any Python that has matplotlib.

Usage: compare_plots.py DIR   (DIR holds summary.json and trajectory_<name>.csv per controller)
Needs matplotlib and numpy (Debian: python3-matplotlib). Every file is written to a temporary
name and renamed, so a failed run leaves no half-written plot. Prints what it wrote on stdout
and what it skipped on stderr.
"""
import csv
import json
import math
import os
import sys

import numpy as np

if __name__ == "__main__":
    # Run as the command line's script: no display, files only. Imported (dpem.plot), the
    # user's backend stays as it is.
    import matplotlib

    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    """Columns of a CSV as float arrays (empty cells are NaN); duplicate names keep the first."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        if name in columns:
            continue
        columns[name] = np.array([float(r[i]) if i < len(r) and r[i] != "" else math.nan
                                  for r in body])
    return columns


def save(fig, directory, stem):
    for ext in ("png", "svg"):
        final = os.path.join(directory, f"{stem}.{ext}")
        temp = os.path.join(directory, f".{stem}.tmp.{os.getpid()}.{ext}")
        fig.savefig(temp, dpi=130 if ext == "png" else None)
        os.replace(temp, final)
    plt.close(fig)
    print(f"wrote {stem}.png and {stem}.svg")


def plot_soc(directory, runs, summary):
    fig, (ax_speed, ax_soc) = plt.subplots(2, 1, figsize=(10, 6), sharex=True, layout="constrained",
                                           gridspec_kw={"height_ratios": [1, 2]})
    first = next(iter(runs.values()))
    ax_speed.plot(first["time_s"], first["cycle_speed_mps"] * 3.6, color="0.3", lw=1)
    ax_speed.set_ylabel("speed (km/h)")
    ax_speed.set_title(f"{summary.get('problem', '')} on {summary.get('cycle', '')}")
    for name, t in runs.items():
        ax_soc.plot(t["time_s"], t["soc"], lw=1.4 if name == "dp" else 1.0,
                    color="k" if name == "dp" else None, label=name)
    ax_soc.set_xlabel("time (s)")
    ax_soc.set_ylabel("SOC (-)")
    ax_soc.grid(alpha=0.3)
    ax_soc.legend(loc="best", ncol=min(len(runs), 6), fontsize="small")
    save(fig, directory, "soc")


def plot_engine_points(directory, runs, map_path):
    m = read_csv(map_path)
    speeds = np.unique(m["speed_rad_s"])
    torques = np.unique(m["torque_Nm"])
    eta = m["efficiency"].reshape(len(speeds), len(torques)).T
    full_load = m["max_torque_Nm"].reshape(len(speeds), len(torques))[:, 0]
    rpm = speeds * 30 / math.pi
    names = [n for n, t in runs.items() if "engine_speed" in t and "engine_torque" in t]
    if not names:
        print("engine_points skipped: no trajectory records engine speed and torque",
              file=sys.stderr)
        return False
    cols = min(3, len(names))
    rows = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols + 1.0, 3.4 * rows), squeeze=False,
                             sharex=True, sharey=True, layout="constrained")
    levels = np.linspace(0.0, np.nanmax(eta), 13)
    contour = None
    for ax, name in zip(axes.flat, names):
        contour = ax.contourf(rpm, torques, eta, levels=levels, cmap="viridis", alpha=0.85)
        lines = ax.contour(rpm, torques, eta, levels=levels[2::2], colors="w", linewidths=0.5)
        ax.clabel(lines, fmt="%.2f", fontsize="x-small")
        ax.plot(rpm, full_load, color="k", lw=1.2)
        t = runs[name]
        on = (t["engine_torque"] > 0) & np.isfinite(t["engine_speed"])
        if "engine_on" in t:
            on &= t["engine_on"] > 0.5
        ax.scatter(t["engine_speed"][on] * 30 / math.pi, t["engine_torque"][on], s=6,
                   color="tab:red", edgecolors="none", alpha=0.7)
        ax.set_title(f"{name} ({int(on.sum())} stages with the engine loaded)", fontsize="medium")
        ax.grid(alpha=0.25)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("engine speed (rpm)")
    for ax in axes[:, 0]:
        ax.set_ylabel("engine torque (N m)")
    fig.colorbar(contour, ax=axes, shrink=0.9, label="brake efficiency (-)")
    save(fig, directory, "engine_points")
    return True


def plot_folder(directory):
    """Draws the figures of the comparison in `directory`; returns the stems written ("soc",
    "engine_points"). Raises ValueError when no controller run completed."""
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    runs = {}
    for c in summary.get("controllers", []):
        path = os.path.join(directory, f"trajectory_{c['name']}.csv")
        if c.get("status") == "optimal" and os.path.exists(path):
            runs[c["name"]] = read_csv(path)
    if not runs:
        raise ValueError("no completed controller runs to plot")
    written = []
    plot_soc(directory, runs, summary)
    written.append("soc")
    map_path = os.path.join(directory, "engine_map.csv")
    if os.path.exists(map_path):
        if plot_engine_points(directory, runs, map_path):
            written.append("engine_points")
    else:
        print("engine_points skipped: no engine_map.csv (a problem without an engine)",
              file=sys.stderr)
    return written


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        plot_folder(argv[1])
    except ValueError as e:
        print(e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
