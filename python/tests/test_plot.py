"""The plot helpers draw what they promise (on the Agg backend)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import dpem  # noqa: E402
import dpem.plot  # noqa: E402
from dpem.examples import parallel_hev  # noqa: E402


@pytest.fixture(scope="module")
def results():
    a = dpem.solve("parallel", cycle="ece15", state_points=51, store_cost_to_go=True)
    b = dpem.solve(parallel_hev.make_problem("ece15", 51, 21), boundary="line",
                   store_cost_to_go=True)
    return a, b


def test_soc_of_several_results(results):
    ax = dpem.plot.soc(list(results), labels=["C++", "Python"])
    assert len(ax.lines) == 2
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), results[1].states["soc"])
    plt.close("all")


def test_engine_operating_points_on_the_map(results):
    ax = dpem.plot.engine_operating_points(results[0])
    points = [l for l in ax.lines if l.get_label().startswith("operating points")]
    assert len(points) == 1 and len(points[0].get_xdata()) > 0
    assert ax.collections  # the map's contours
    # A Python model: only the points, unless a map is given.
    dpem.plot.engine_operating_points(results[1],
                                      engine_map=dpem.load_problem("parallel").engine_map())
    plt.close("all")


def test_cost_to_go_heat_map(results):
    ax = dpem.plot.cost_to_go(results[0])
    assert ax.collections
    ax = dpem.plot.cost_to_go(results[1], stage=range(0, 50))
    plain = dpem.solve(parallel_hev.make_problem("ece15", 21, 11), boundary="line",
                       forward="interpolate")
    with pytest.raises(ValueError, match="store_cost_to_go"):
        dpem.plot.cost_to_go(plain)
    dpem.plot.signals(list(results), ["soc", "engine_torque"])
    plt.close("all")


def test_compare_folder_draws_what_the_command_line_draws(tmp_path):
    # The files of a small comparison, as `dpem compare` writes them; the same module
    # (dpem.compare_plots) draws them for the command line.
    (tmp_path / "summary.json").write_text(
        '{"problem": "toy", "cycle": "tiny", "controllers": [{"name": "dp", "status": '
        '"optimal"}, {"name": "lost", "status": "infeasible"}]}')
    (tmp_path / "trajectory_dp.csv").write_text(
        "time_s,cycle_speed_mps,soc,engine_speed,engine_torque,engine_on\n"
        "0,0,0.5,0,0,0\n1,5,0.49,200,60,1\n2,8,0.48,250,80,1\n3,,0.5,,,\n")
    rows = ["speed_rad_s,torque_Nm,efficiency,max_torque_Nm"]
    for w in (100.0, 300.0, 500.0):
        for t in (0.0, 50.0, 100.0):
            rows.append(f"{w},{t},{0.3 * t / (t + 20.0) if t <= 90 else ''},90")
    (tmp_path / "engine_map.csv").write_text("\n".join(rows) + "\n")
    assert dpem.plot.compare_folder(tmp_path) == ["soc", "engine_points"]
    for name in ("soc.png", "soc.svg", "engine_points.png", "engine_points.svg"):
        assert (tmp_path / name).stat().st_size > 1000
    (tmp_path / "summary.json").write_text('{"controllers": []}')
    with pytest.raises(ValueError):
        dpem.plot.compare_folder(tmp_path)
