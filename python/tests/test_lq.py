"""The scalar LQ problem of tests/dp/lq_problems.hpp as a Python model: the same result as the C++
model to 1e-12, and the Riccati value as the C++ test (tests/dp/test_lq.cpp) checks it."""

import json
import subprocess

import numpy as np
import pytest

import dpem

A, B, Q, R, P, X0, STAGES = 0.9, 0.5, 1.0, 1.0, 2.0, 1.0, 15


def lq_model(x, u, w, stage):
    # The C++ lambda's expressions, element-wise: x+ = a x + b u, g = q x^2 + r u^2.
    return [A * x[0] + B * u[0]], Q * x[0] ** 2 + R * u[0] ** 2


def lq_problem(state_points, input_points):
    return dpem.Problem(
        lq_model,
        states={"x": dpem.Axis.uniform(-1.5, 1.5, state_points)},
        inputs={"u": dpem.Axis.uniform(-1.5, 1.5, input_points)},
        num_stages=STAGES,
        initial_state=[X0],
        terminal_cost=lambda x: P * x[0] * x[0])


def riccati():
    pk, gain = P, 0.0
    for _ in range(STAGES):
        gain = A * B * pk / (R + B * B * pk)
        pk = Q + A * A * pk - A * B * pk * gain
    return pk * X0 * X0, -gain * X0


def reference(program, state_points, input_points, forward):
    out = subprocess.run([program, str(state_points), str(input_points), forward],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.mark.parametrize("forward", ["interpolate", "reoptimize"])
def test_python_model_equals_cpp_model(lq_reference, forward):
    ref = reference(lq_reference, 401, 1201, forward)
    assert (ref["a"], ref["b"], ref["q"], ref["r"], ref["p"]) == (A, B, Q, R, P)
    r = dpem.solve(lq_problem(401, 1201), forward=forward)
    assert r.ok, r.message
    assert r.cost == pytest.approx(ref["cost"], abs=1e-12, rel=1e-12)
    assert r.cost_to_go_initial == pytest.approx(ref["cost_to_go_initial"], abs=1e-12, rel=1e-12)
    assert r.terminal_cost == pytest.approx(ref["terminal_cost"], abs=1e-12, rel=1e-12)
    np.testing.assert_allclose(r.states["x"], ref["states"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.inputs["u"], ref["inputs"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.stage_cost, ref["stage_cost"], rtol=0, atol=1e-12)
    assert r.cost == pytest.approx(r.stage_cost.sum() + r.terminal_cost, rel=1e-14)


def test_matches_riccati_as_the_cpp_test():
    exact, first_input = riccati()
    r = dpem.solve(lq_problem(401, 1201))
    assert r.ok, r.message
    assert abs(r.cost_to_go_initial - exact) <= 2e-3 * exact
    assert abs(r.cost - exact) <= 2e-3 * exact
    assert abs(r.inputs["u"][0] - first_input) <= 0.01
    # The forward cost is achievable, so it can only lie above the true optimum.
    assert r.cost >= exact - 1e-12


def test_error_shrinks_with_state_grid_refinement():
    exact, _ = riccati()
    coarse = dpem.solve(lq_problem(101, 3001))
    fine = dpem.solve(lq_problem(401, 3001))
    assert abs(coarse.cost_to_go_initial - exact) > 4 * abs(fine.cost_to_go_initial - exact)


def test_results_do_not_depend_on_threads_or_blocks():
    one = dpem.solve(lq_problem(201, 401), threads=1)
    # Small blocks and no per-thread minimum: many model calls, from two threads at once.
    two = dpem.solve(lq_problem(201, 401), threads=2, block_pairs=4000, min_pairs_per_thread=0)
    assert two.statistics["threads"] == 2
    assert two.cost == one.cost
    np.testing.assert_array_equal(two.states["x"], one.states["x"])
    np.testing.assert_array_equal(two.inputs["u"], one.inputs["u"])


def test_scalar_reference_implementation_agrees():
    a = dpem.solve(lq_problem(51, 101))
    b = dpem.solve(lq_problem(51, 101), implementation="scalar")
    assert b.cost == pytest.approx(a.cost, rel=1e-12)
    np.testing.assert_allclose(b.inputs["u"], a.inputs["u"], atol=1e-12)


def test_terminal_cost_table_equals_function_on_nodes():
    # A table holds G_N at the nodes and interpolates between them; with the nearest-node
    # interpolation both forms coincide wherever the next state lands on a node.
    axis = dpem.Axis.uniform(-1.5, 1.5, 61)
    table = P * axis.values ** 2
    base = lq_problem(61, 121)
    tab = lq_problem(61, 121)
    tab.terminal_cost = table
    r_tab = dpem.solve(tab, store_cost_to_go=True)
    assert r_tab.ok
    np.testing.assert_array_equal(r_tab.cost_to_go(STAGES), table)
    r_fun = dpem.solve(base)
    # Linear interpolation of x^2 overestimates between nodes by at most h^2 / 4 per unit p.
    assert r_tab.cost_to_go_initial >= r_fun.cost_to_go_initial - 1e-12
    assert r_tab.cost_to_go_initial - r_fun.cost_to_go_initial < P * 0.05 ** 2


def test_cost_to_go_tables():
    r = dpem.solve(lq_problem(101, 201), store_cost_to_go=True)
    assert r.has_cost_to_go
    j0 = r.cost_to_go(0)
    assert j0.shape == (101,)
    x = dpem.Axis.uniform(-1.5, 1.5, 101).values
    assert np.interp(X0, x, j0) == pytest.approx(r.cost_to_go_initial, rel=1e-12)
    np.testing.assert_allclose(r.cost_to_go(-1), P * x * x, rtol=1e-15)
    assert r.policy(0)["u"].shape == (101,)
    with pytest.raises(IndexError):
        r.cost_to_go(STAGES + 1)
    plain = dpem.solve(lq_problem(101, 201), forward="interpolate")  # keeps only the policy
    with pytest.raises(ValueError, match="store_cost_to_go"):
        plain.cost_to_go(0)
