"""dpem.compare from Python equals `dpem compare` on the command line (the built binary): the same
summary.json, the same trajectory CSVs; results per controller with numpy trajectories."""

import json
import re
import subprocess

import numpy as np
import pytest

import dpem

# Wall-clock figures differ from run to run; everything else must be equal.
TIMES = {"solve_time_s", "backward_time_s", "forward_time_s", "setup_time_s", "run_time_s",
         "build_time_s"}
# Times within the notes ("backward sweep 0.01 s, ...").
SECONDS = re.compile(r"\b\d+(\.\d*)?(e[-+]?\d+)? s\b")


def cli_compare(cli, folder, *args, expect=0):
    p = subprocess.run([cli, "compare", *args, "--out", str(folder), "--no-plots", "--quiet"],
                       capture_output=True, text=True)
    assert p.returncode == expect, p.stderr
    return json.loads((folder / "summary.json").read_text())


def assert_same(py, cli, where="summary"):
    """Equal JSON values, floats to 1e-12, wall-clock times skipped."""
    if isinstance(cli, dict):
        assert isinstance(py, dict) and set(py) == set(cli), where
        for k in cli:
            if k not in TIMES:
                assert_same(py[k], cli[k], where + "." + k)
    elif isinstance(cli, list):
        assert isinstance(py, list) and len(py) == len(cli), where
        for i, (a, b) in enumerate(zip(py, cli)):
            assert_same(a, b, "%s[%d]" % (where, i))
    elif isinstance(cli, float):
        assert py == pytest.approx(cli, rel=1e-12, abs=1e-15), where
    elif isinstance(cli, str) and where.endswith(".note"):
        assert SECONDS.sub("T s", py) == SECONDS.sub("T s", cli), where
    else:
        assert py == cli, where


@pytest.fixture(scope="module")
def ece15():
    return dpem.compare("parallel", cycle="ece15")


def test_parallel_equals_command_line(cli, tmp_path, ece15):
    summary = cli_compare(cli, tmp_path, "parallel", "--cycle", "ece15")
    assert_same(ece15.summary, summary)
    assert ece15.names == [c["name"] for c in summary["controllers"]]
    assert ece15.names == [c["name"] for c in dpem.controllers("parallel")]
    for name in ece15:
        r = ece15[name]
        assert r.ok, (name, r.message)
        assert r.trajectory_csv() == (tmp_path / ("trajectory_%s.csv" % name)).read_text()
        # The result's summary is that controller's entry of summary.json.
        assert r.summary is not None and r.summary["name"] == name


def test_results_hold_numpy_trajectories(ece15):
    ecms = ece15["ecms"]
    assert isinstance(ecms.states["soc"], np.ndarray)
    assert len(ecms.time) == len(ecms.states["soc"]) == 196
    assert len(ecms.inputs["torque_split"]) == 195
    # The controller's own column: ECMS's equivalence factor, constant after shooting.
    s = ecms.signals["equivalence_factor"]
    assert np.all(s == s[0])
    assert s[0] == ecms.summary["details"]["equivalence_factor"]
    for name in ece15:
        r = ece15[name]
        fuel = r.signals["fuel_rate"].sum() * r.step
        assert fuel == pytest.approx(r.summary["fuel_kg"], rel=1e-12)
        assert r.states["soc"][-1] == pytest.approx(r.summary["final_soc"], rel=1e-15)
    gaps = ece15.gap_to_dp_percent()
    assert gaps["dp"] == 0.0 and gaps["rule"] > 0.0
    # DP's own run in the comparison is the plain DP solve.
    dp = dpem.solve("parallel", cycle="ece15")
    np.testing.assert_array_equal(ece15["dp"].states["soc"], dp.states["soc"])
    assert ece15["dp"].summary["fuel_kg"] == dp.summary["fuel_kg"]
    assert "ecms" in ece15.table and "gap DP" in ece15.table


def test_options_configs_and_subset_equal_command_line(cli, tmp_path):
    problem = tmp_path / "heavy.toml"
    problem.write_text("[vehicle]\nmass = 1700.0\n")
    controllers = tmp_path / "ctl.toml"
    controllers.write_text("[aecms]\nproportional_gain = 10.0\n")
    summary = cli_compare(cli, tmp_path / "cli", "parallel", "--cycle", "ece15", "--config",
                          str(problem), "--controller-config", str(controllers),
                          "--controllers", "dp,aecms,rule", "--state-points", "101",
                          "--soc-correction", "fixed", "--threads", "1")
    for config, ctl in ((str(problem), str(controllers)),
                        ({"vehicle": {"mass": 1700.0}}, {"aecms.proportional_gain": 10.0})):
        c = dpem.compare("parallel", cycle="ece15", config=config, controller_config=ctl,
                         controllers=["dp", "aecms", "rule"], state_points=101,
                         soc_correction="fixed", threads=1, out=tmp_path / "py")
        assert c.names == ["dp", "aecms", "rule"]
        assert_same(c.summary, summary)
        assert c.summary["soc_valuation"] == "fixed"
        for name in c:
            assert ((tmp_path / "py" / ("trajectory_%s.csv" % name)).read_text()
                    == (tmp_path / "cli" / ("trajectory_%s.csv" % name)).read_text())
        assert ((tmp_path / "py" / "engine_map.csv").read_text()
                == (tmp_path / "cli" / "engine_map.csv").read_text())
        assert_same(json.loads((tmp_path / "py" / "summary.json").read_text()), summary)


def test_controller_config_and_listing():
    config = dpem.default_controller_config()
    assert {"ecms", "aecms", "pmp", "shooting", "rule"} <= set(config)
    names = [e["name"] for e in dpem.controllers()]
    assert names[:4] == ["dp", "ecms", "aecms", "pmp"]
    assert all(e["needs"] for e in dpem.controllers())


def test_the_controllers_of_a_problem_are_those_its_capabilities_admit(tmp_path, cli):
    # The series HEV's "rule" is the power follower, the parallel's its own rules.
    series = {e["name"]: e for e in dpem.controllers("series")}
    assert list(series) == ["dp", "ecms", "aecms", "pmp", "rule", "thermostat"]
    assert "genset" in series["rule"]["needs"]
    assert [e["name"] for e in dpem.controllers("supercap-ev")] == ["dp", "filter"]
    # The flywheel hybrid through Python and the command line: the same summary.
    py = dpem.compare("flywheel", cycle="ece15")
    assert py.names == ["dp", "hysteresis"]
    assert py.results["hysteresis"].status == "completed"
    assert_same(py.summary, cli_compare(cli, tmp_path / "cli", "flywheel", "--cycle", "ece15"))


def test_bad_input():
    with pytest.raises(ValueError, match="controllers: .*'ecmss'"):
        dpem.compare("parallel", cycle="ece15", controllers="dp,ecmss")
    with pytest.raises(dpem.ConfigError, match="ecms"):
        dpem.compare("parallel", cycle="ece15", controller_config={"ecms": {"no_such": 1.0}})
    with pytest.raises(ValueError, match="soc_correction: expected 'dp' or 'fixed'"):
        dpem.compare("parallel", cycle="ece15", controllers="rule", soc_correction="best")
    with pytest.raises(ValueError, match="boundary: expected one of"):
        dpem.compare("parallel", cycle="ece15", boundary="lines")
    with pytest.raises(TypeError, match="built-in problem"):
        dpem.compare(object())
    # A policy table belongs to DP solves only.
    r = dpem.compare("parallel", cycle="ece15", controllers="rule")["rule"]
    with pytest.raises(ValueError, match="no policy table"):
        r.policy(0)
    with pytest.raises(KeyError, match="no controller 'dp'"):
        dpem.compare("parallel", cycle="ece15", controllers="rule")["dp"]


def test_infeasible_controller_is_a_status(cli, tmp_path):
    # The final box out of reach: DP reports it as a status and the comparison goes on.
    toml = tmp_path / "no_charge.toml"
    toml.write_text("[battery]\nmax_charge_current = 1e-6\n[soc]\nfinal_min = 0.55\n")
    summary = cli_compare(cli, tmp_path / "cli", "parallel", "--cycle", "ece15", "--config",
                          str(toml), "--controllers", "dp,rule", expect=3)
    c = dpem.compare("parallel", cycle="ece15", config=str(toml), controllers="dp,rule")
    assert not c.ok
    assert c["dp"].status == "infeasible" and "stage" in c["dp"].message
    assert len(c["dp"].states["soc"]) == 0
    assert c["dp"].trajectory_csv() is None
    assert_same(c.summary, summary)


def test_progress_and_interrupt():
    seen = []
    dpem.compare("parallel", cycle="ece15", controllers="dp,rule",
                 progress=lambda done, total: seen.append((done, total)))
    assert seen and seen[-1][0] == seen[-1][1]

    def interrupt(done, total):
        if done == 10:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        dpem.compare("parallel", cycle="ece15", controllers="dp,rule", progress=interrupt)
    assert dpem.compare("parallel", cycle="ece15", controllers="rule").ok


def test_sdp_trained_on_other_cycles_equals_command_line(cli, tmp_path):
    if "sdp" not in [c["name"] for c in dpem.controllers("parallel")]:
        pytest.skip("dpem was built without SuiteSparse: no stochastic DP")
    args = dict(cycle="jp1015", controllers="dp,sdp", state_points=51, threads=1)
    py = dpem.compare("parallel", train_cycles=["ece15", "eudc"], **args)
    summary = cli_compare(cli, tmp_path, "parallel", "--cycle", "jp1015", "--controllers",
                          "dp,sdp", "--state-points", "51", "--threads", "1",
                          "--train-cycles", "ece15,eudc")
    assert_same(py.summary, summary)
    assert "trained on ece15,eudc" in py["sdp"].summary["note"]
    assert py["sdp"].ok
    with pytest.raises(Exception, match="no_such_cycle"):
        dpem.compare("parallel", train_cycles="ece15,no_such_cycle.csv", **args)
