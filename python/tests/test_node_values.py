"""A Python model's state-only part (Problem(nodes=...)): computed once per stage and node in the
backward sweep, read by the model as stage.nodes, and the same result as the model computing it
per pair."""

import collections

import numpy as np
import pytest

import dpem

DEMAND = np.array([1.0, 2.0, 0.5, -1.0, 1.5, 0.0, 2.0, 1.0])
POINTS = 41


def efficiency(soc):
    # A state-dependent term: the discharge rate grows away from SOC 0.5.
    return (1.0 + (soc - 0.5) ** 2) / 10.0


def per_pair_model(x, u, w, stage):
    return [x[0] - stage.h * u[0] * efficiency(x[0])], (u[0] - w.demand) ** 2 + 0.25 * u[0] ** 2


def node_model(x, u, w, stage):
    e = stage.nodes[0]
    return [x[0] - stage.h * u[0] * e], (u[0] - w.demand) ** 2 + 0.25 * u[0] ** 2


def problem(model, nodes=None):
    return dpem.Problem(
        model,
        states={"soc": dpem.Axis.uniform(0.0, 1.0, POINTS)},
        inputs={"u": dpem.Axis.uniform(-2.0, 2.0, 81)},
        exogenous={"demand": DEMAND},
        initial_state=0.5123, final_box=(0.5, 0.55), nodes=nodes)


@pytest.mark.parametrize("boundary", ["none", "line", "levelset"])
@pytest.mark.parametrize("threads", [1, 2])
def test_nodes_give_the_per_pair_result(boundary, threads):
    def nodes(x, w, stage):
        return [efficiency(x[0])]

    options = dict(boundary=boundary, threads=threads, min_pairs_per_thread=0,
                   forward="reoptimize", store_cost_to_go=True)
    a = dpem.solve(problem(per_pair_model), **options)
    b = dpem.solve(problem(node_model, nodes), **options)
    assert a.ok and b.ok, (a.message, b.message)
    assert b.cost == a.cost
    np.testing.assert_array_equal(b.states["soc"], a.states["soc"])
    np.testing.assert_array_equal(b.inputs["u"], a.inputs["u"])


def test_nodes_are_computed_once_per_stage_and_node():
    seen = collections.Counter()

    def nodes(x, w, stage):
        assert stage.size == len(x[0])
        for s in x[0]:
            seen[(stage.k, float(s))] += 1
        return [efficiency(x[0])]

    r = dpem.solve(problem(node_model, nodes), threads=1, forward="interpolate",
                   exact_final_stages=0)
    assert r.ok, r.message
    n = len(DEMAND)
    # Every stage sees the 41 nodes (distinct states), once each, and the forward run's state
    # twice (the policy's check of its input, and the step).
    for k in range(n):
        states = [s for (j, s) in seen if j == k]
        assert len(states) >= POINTS, k
    assert sum(seen.values()) == n * POINTS + 2 * n


def test_bad_nodes_output_is_named():
    def nodes(x, w, stage):
        return [np.zeros(3)]

    with pytest.raises(ValueError, match="nodes"):
        dpem.solve(problem(node_model, nodes))
