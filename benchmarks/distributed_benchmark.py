#!/usr/bin/env python3
"""One problem's backward sweep split over MPI ranks (`mpirun -n R dpem solve`) against the same
solve on one process with 1 and R threads: time, (x, u) pairs per second, memory per rank, bytes
exchanged per stage, and the parallel efficiency T_1 / (R T_R) against the floor of a perfect
split (T_1 / R). A benchmark, not a test: it prints Markdown tables (see RESULTS.md, "Scale: one
problem over ranks") and the constants of the scaling model.

The problem is examples/configs/parallel_three_states.toml: the parallel HEV with the engine's
on/off state and the previous gear (3 states, the gear chosen by DP, the level set), on the NEDC. Times are the best of --repeats runs, taken
from summary.json (the backward sweep's own time, and the part of it spent in the exchanges).

Usage (from the repository root, after building the release preset):
    /usr/bin/python3 benchmarks/distributed_benchmark.py --dpem build/release/apps/dpem \\
        [--points 201] [--memory-points 801] [--ranks 2,3] [--repeats 3]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "configs",
                      "parallel_three_states.toml")


def solve(dpem, folder, points, ranks, threads, tag):
    """summary.json of one solve: ranks 0 for one process without MPI."""
    out = os.path.join(folder, tag)
    args = [dpem, "solve", "parallel", "--config", CONFIG, "--state-points", str(points),
            "--input-points", "21", "--threads", str(threads), "-q", "--out", out]
    if ranks > 0:
        args = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks),
                "--bind-to", "none"] + args
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    subprocess.run(args, check=True, env=env)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "trajectory.csv")) as f:
        summary["trajectory"] = f.read()
    subprocess.run(["rm", "-rf", out], check=True)
    return summary


def best(dpem, folder, points, ranks, threads, repeats, tag):
    runs = [solve(dpem, folder, points, ranks, threads, tag) for _ in range(repeats)]
    return min(runs, key=lambda s: s["backward_time_s"])


def mib(b):
    return b / (1024.0 * 1024.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--dpem", default="build/release/apps/dpem")
    parser.add_argument("--points", type=int, default=201, help="SOC points of the timed solves")
    parser.add_argument("--memory-points", type=int, default=801,
                        help="SOC points of the memory table (0: none)")
    parser.add_argument("--ranks", default="2,3", help="ranks of the memory table, beside 1")
    parser.add_argument("--repeats", type=int, default=3)
    a = parser.parse_args()
    folder = tempfile.mkdtemp(prefix="dpem-distributed-")

    one = best(a.dpem, folder, a.points, 0, 1, a.repeats, "one")
    two_threads = best(a.dpem, folder, a.points, 0, 2, a.repeats, "threads")
    two_ranks = best(a.dpem, folder, a.points, 2, 1, a.repeats, "ranks")
    if two_ranks["trajectory"] != one["trajectory"]:
        sys.exit("the 2-rank trajectory differs from one process's")
    stages = one["options"]["stages"]
    grid = one["options"]["state_grid"]
    nodes = grid[0] * grid[1] * grid[2]
    pairs = one["pairs_evaluated"]

    print(f"\n### {grid[0]} x {grid[1]} x {grid[2]} states ({nodes} nodes), "
          f"{one['options']['input_grid']} inputs, {stages} stages, level set\n")
    print("| run | backward s | pairs/s | exchanges s (share) | efficiency T1/(R TR) "
          "| floor T1/R s | peak MiB per rank | received per stage per rank |")
    print("|---|---|---|---|---|---|---|---|")
    t1 = one["backward_time_s"]
    for name, s, r in (("1 process, 1 thread", one, 1), ("1 process, 2 threads", two_threads, 2),
                       ("2 ranks, 1 thread each", two_ranks, 2)):
        t = s["backward_time_s"]
        d = s.get("distributed")
        exch = d["exchange_time_s_per_process"][0] if d else 0.0
        peak = d["peak_bytes_per_process"] if d else [s["peak_bytes"]]
        received = (f"{d['exchange_bytes_per_process'][0] / stages / 1024:.1f} KiB" if d
                    else "-")
        print(f"| {name} | {t:.3f} | {pairs / t:.3g} | {exch:.3f} ({exch / t:.0%}) | "
              f"{t1 / (r * t):.2f} | {t1 / r:.3f} | "
              f"{', '.join(f'{mib(p):.1f}' for p in peak)} | {received} |")

    # The scaling model's constants: the compute per stage and node, the bytes per stage.
    d = two_ranks["distributed"]
    per_stage_compute = t1 / stages
    per_stage_bytes = 8 * nodes * 2  # J and V of every node
    print(f"\ncompute per stage (1 thread): {per_stage_compute * 1e3:.3f} ms; a stage's tables: "
          f"{per_stage_bytes / 1024:.1f} KiB (J and V); exchange time per stage at 2 ranks: "
          f"{', '.join(f'{e / stages * 1e3:.3f}' for e in d['exchange_time_s_per_process'])} ms "
          f"per rank (including the wait for the slower rank)")

    if a.memory_points > 0:
        print(f"\n### Memory per rank, {a.memory_points} SOC points (one run each)\n")
        print("| ranks | peak MiB per rank | of one process | backward s | same trajectory |")
        print("|---|---|---|---|---|")
        base = solve(a.dpem, folder, a.memory_points, 0, 1, "memory1")
        print(f"| 1 | {mib(base['peak_bytes']):.1f} | 1.00 | {base['backward_time_s']:.2f} | - |")
        for r in [int(x) for x in a.ranks.split(",")]:
            s = solve(a.dpem, folder, a.memory_points, r, 1, f"memory{r}")
            peak = s["distributed"]["peak_bytes_per_process"]
            same = "yes" if s["trajectory"] == base["trajectory"] else "NO"
            print(f"| {r} | {', '.join(f'{mib(p):.1f}' for p in peak)} | "
                  f"{max(peak) / base['peak_bytes']:.2f} | {s['backward_time_s']:.2f} | {same} |")
    subprocess.run(["rm", "-rf", folder], check=True)


if __name__ == "__main__":
    main()
