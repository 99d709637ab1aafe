#!/usr/bin/env python3
"""The fuel of a one-parameter sweep against that parameter, one curve per cycle and sweep folder.

Usage: plot_sweep.py KEY OUT.png LABEL=DIR [LABEL=DIR ...]
  KEY    the swept key, a column of DIR/table.csv (gearbox.final_drive)
  DIR    a `dpem sweep --out` folder; LABEL names its curves (conventional, parallel)

Draws the SOC-corrected fuel (l/100 km) of the points whose status is optimal, marks each curve's
least value, and prints it; infeasible points are left out (the curve ends where the vehicle no
longer follows the cycle). Written to a temporary name, then renamed.
Needs matplotlib (Debian: python3-matplotlib).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def curves(folder, key):
    """{cycle: [(value, fuel)]} of the optimal points of one sweep folder."""
    by_cycle = {}
    with open(os.path.join(folder, "table.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if key not in row:
                sys.exit(f"plot_sweep.py: {folder}/table.csv has no column {key}")
            if row["status"] != "optimal":
                continue
            cycle = row.get("cycle", "")
            fuel = float(row["soc_corrected_fuel_l_per_100km"])
            by_cycle.setdefault(cycle, []).append((float(row[key]), fuel))
    return by_cycle


def main(argv):
    if len(argv) < 4 or any("=" not in a for a in argv[3:]):
        sys.exit(__doc__)
    key, out = argv[1], argv[2]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for spec in argv[3:]:
        label, folder = spec.split("=", 1)
        for cycle, points in sorted(curves(folder, key).items()):
            points.sort()
            xs, ys = [p[0] for p in points], [p[1] for p in points]
            (line,) = ax.plot(xs, ys, marker=".", label=f"{label}, {cycle}")
            best = min(points, key=lambda p: p[1])
            ax.plot([best[0]], [best[1]], "o", color=line.get_color(), markersize=9,
                    fillstyle="none")
            print(f"{label} {cycle}: least {best[1]:.3f} l/100 km at {key} = {best[0]:g} "
                  f"({len(points)} optimal points)")
    ax.set_xlabel(key)
    ax.set_ylabel("SOC-corrected fuel (l/100 km)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    root, ext = os.path.splitext(out)
    temporary = f"{root}.tmp{os.getpid()}{ext}"
    fig.savefig(temporary, dpi=110)
    os.replace(temporary, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
