"""A Python model's shift (Problem(increment=...), dp::Model::StateIncrement): where a one-state
model's next state is x + increment(u), the backward sweep asks for the increments once per stage
instead of calling the model for every block of pairs, with the same result to the last bit."""

import numpy as np
import pytest

import dpem

DEMAND = np.array([1.0, 2.0, 0.5, -1.0, 1.5, 0.0, 2.0, 1.0, -0.5, 1.0])


def change(u, stage):
    return -stage.h * 0.1 * u[0]


def cost(u, w):
    return (u[0] - w.demand) ** 2 + 0.25 * u[0] ** 2


class Counted:
    """The model, counting the pairs it is called for."""

    def __init__(self):
        self.pairs = 0

    def __call__(self, x, u, w, stage):
        self.pairs += len(x[0])
        return [x[0] + change(u, stage)], cost(u, w)


def problem(model, increment=None):
    return dpem.Problem(
        model,
        states={"soc": dpem.Axis.uniform(0.0, 1.0, 41)},
        inputs={"u": dpem.Axis.uniform(-2.0, 2.0, 81)},
        exogenous={"demand": DEMAND},
        initial_state=0.5123, final_box=(0.5, 0.55), increment=increment)


def increment(u, w, stage):
    if stage.k % 3 == 1:
        return None  # not offered at every stage: the two ways mix
    return change(u, stage), cost(u, w)


@pytest.mark.parametrize("boundary", ["none", "line"])
@pytest.mark.parametrize("threads", [1, 2])
def test_the_increment_gives_the_models_result_bitwise(boundary, threads):
    options = dict(boundary=boundary, threads=threads, min_pairs_per_thread=0,
                   store_cost_to_go=True)
    a = dpem.solve(problem(Counted()), **options)
    b = dpem.solve(problem(Counted(), increment), **options)
    assert a.ok and b.ok, (a.message, b.message)
    assert b.cost == a.cost
    np.testing.assert_array_equal(b.states["soc"], a.states["soc"])
    np.testing.assert_array_equal(b.inputs["u"], a.inputs["u"])
    np.testing.assert_array_equal(b.cost_to_go(0), a.cost_to_go(0))


def test_the_model_is_not_called_where_the_increment_is_offered():
    without, with_increment = Counted(), Counted()
    options = dict(boundary="none", threads=1, forward="interpolate", exact_final_stages=0)
    assert dpem.solve(problem(without), **options).ok
    assert dpem.solve(problem(with_increment, increment), **options).ok
    # Offered at the stages k = 0 .. N - 2 with k % 3 != 1; the last stage and the forward run
    # call the model in both.
    offered = sum(1 for k in range(len(DEMAND) - 1) if k % 3 != 1)
    assert without.pairs - with_increment.pairs == offered * 41 * 81


def test_a_wrong_increment_is_named():
    def short(u, w, stage):
        return np.zeros(3), cost(u, w)

    with pytest.raises(ValueError, match="increment"):
        dpem.solve(problem(Counted(), short), threads=1)


def test_the_increment_needs_one_state_and_a_function():
    with pytest.raises(TypeError, match="increment"):
        problem(Counted(), increment=3.0)
    with pytest.raises(ValueError, match="one-state"):
        dpem.Problem(Counted(), states={"a": dpem.Axis.uniform(0, 1, 3),
                                        "b": dpem.Axis.uniform(0, 1, 3)},
                     inputs={"u": dpem.Axis.uniform(-1, 1, 3)}, num_stages=2,
                     initial_state=[0.5, 0.5], increment=increment)
