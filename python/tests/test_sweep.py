"""dpem.sweep: the rows of `dpem sweep`'s table.json, point for point, from Python."""
import json
import subprocess

import pytest

import dpem

SWEEP = """cycle = "ece15"
[run]
problem = "parallel"
[grid]
state_points = 26
input_points = 11
[sweep]
cycles = ["ece15", "udds"]
"gearbox.final_drive" = [0.9, 1.1]
battery.capacity_ah = [6, -1]
"""


def steady(rows):
    return [{k: v for k, v in row.items() if k != "seconds"} for row in rows]


def test_rows_equal_the_command_line(cli, tmp_path):
    file = tmp_path / "sweep.toml"
    file.write_text(SWEEP)
    out = tmp_path / "out"
    subprocess.run([cli, "sweep", str(file), "--out", str(out), "-q"], check=True)
    expected = json.loads((out / "table.json").read_text())["rows"]
    rows = dpem.sweep(file)
    assert len(rows) == 8
    assert steady(rows) == steady(expected)
    assert steady(dpem.sweep(file, jobs=2)) == steady(expected)
    # The failing points (-1 Ah) are rows, the others optimal.
    assert [r["status"] for r in rows].count("error") == 4
    assert all(r["status"] == "optimal" for r in rows if r["battery.capacity_ah"] == 6)


def test_a_bad_sweep_raises_before_any_work(tmp_path):
    file = tmp_path / "bad.toml"
    file.write_text(SWEEP.replace('"gearbox.final_drive"', '"gearbox.no_such_key"'))
    with pytest.raises(dpem.RunError, match="has no parameter gearbox.no_such_key"):
        dpem.sweep(file)
    with pytest.raises(ValueError):
        dpem.sweep(file)
