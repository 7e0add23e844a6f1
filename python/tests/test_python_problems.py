"""Problems defined in Python: every stepper runs on them, and a Python copy of a built-in
problem follows the C++ one to rounding."""

import numpy as np
import pytest

import tvsolve
from tvsolve.numpy_problems import paper_linear, rotation2x2


@pytest.mark.parametrize("stepper", tvsolve.steppers())
def test_a_python_problem_follows_the_cpp_one(stepper):
    kwargs = dict(
        stepper=stepper, tf=10.0, noise=["constant:200", "uniform:0,1"], seed=2, window=(1.0, 4.0)
    )
    ours = tvsolve.run(problem=paper_linear(), **kwargs)
    cpp = tvsolve.run(problem="paper-linear", **kwargs)
    assert ours.summary.status == cpp.summary.status == "completed"
    assert ours.summary.problem == "paper-linear (python)"
    np.testing.assert_array_equal(ours.trace.t, cpp.trace.t)
    # numpy and Eigen round differently in the last bits; the runs stay within 1e-9 relative.
    np.testing.assert_allclose(ours.trace.residual, cpp.trace.residual, rtol=1e-9, atol=1e-12)
    assert ours.summary.mssre == pytest.approx(cpp.summary.mssre, rel=1e-9)


def test_the_numpy_problems_evaluate_as_the_cpp_ones():
    p = paper_linear(3, 4)
    c = tvsolve.problem("paper-linear", {"m": 3, "n": 4})
    x = np.array([0.3, -1.0, 2.0, 0.5])
    for ours, theirs in zip(p.evaluate(x, 0.7), c.evaluate(x, 0.7)):
        np.testing.assert_allclose(ours, theirs, rtol=1e-14, atol=1e-15)
    y = np.array([0.2, -0.4])
    for ours, theirs in zip(
        rotation2x2().evaluate(y, 1.3), tvsolve.problem("rotation2x2").evaluate(y, 1.3)
    ):
        np.testing.assert_allclose(ours, theirs, rtol=1e-14, atol=1e-15)
    assert (p.rows, p.cols, p.name) == (3, 4, "paper-linear (python)")
    np.testing.assert_array_equal(p.default_initial_state(), np.zeros(4))


def scalar(f_t=True, **changes):
    functions = dict(
        f=lambda x, t: np.array([x[0] ** 2 - (2 + np.sin(t))]),
        J=lambda x, t: np.array([[2 * x[0]]]),
        f_t=(lambda x, t: np.array([-np.cos(t)])) if f_t else None,
    )
    functions.update(changes)
    return tvsolve.FunctionProblem(
        "sqrt", 1, 1, x0=[1.0], exact=lambda t: np.array([np.sqrt(2 + np.sin(t))]), **functions
    )


def test_every_stepper_tracks_a_python_problem():
    p = scalar()
    assert p.has_exact_solution()
    for stepper in tvsolve.steppers():
        r = tvsolve.run(problem=p, stepper=stepper, dt=0.01, tf=10.0, states=True)
        assert r.summary.status == "completed", stepper
        error = np.abs(r.trace.x[:, 0] - [p.exact_solution(t)[0] for t in r.trace.t])
        # NRI is O(dt), the others O(dt^2): after the transient every one is within 2e-2.
        assert error[r.trace.t > 5].max() < 2e-2, stepper
        np.testing.assert_allclose(
            r.trace.residual,
            np.abs(r.trace.x[:, 0] ** 2 - 2 - np.sin(r.trace.t)),
            rtol=1e-12,
            atol=1e-15,
        )


def test_callback_errors_arrive_as_python_exceptions():
    with pytest.raises(ZeroDivisionError):
        tvsolve.run(problem=scalar(f=lambda x, t: 1 / 0), stepper="nri")
    with pytest.raises(
        ValueError, match=r"problem 'sqrt': J\(x, t\) returned shape \(2,\), expected \(1, 1\)"
    ):
        tvsolve.run(problem=scalar(J=lambda x, t: np.zeros(2)), stepper="nri")
    with pytest.raises(ValueError, match="returned str, not an array of numbers"):
        tvsolve.run(problem=scalar(f=lambda x, t: "one"), stepper="nri")
    with pytest.raises(
        ValueError, match="stepper 'znn' reads f_t, and problem 'sqrt' defines none"
    ):
        tvsolve.run(problem=scalar(f_t=False), stepper="znn")
    assert tvsolve.run(problem=scalar(f_t=False), stepper="nri").summary.status == "completed"
    with pytest.raises(ValueError, match="settings are for a problem given by name"):
        tvsolve.run(problem=scalar(), settings={"m": 3})
    with pytest.raises(ValueError, match="x0 has 2 values, the problem has 1 unknowns"):
        tvsolve.FunctionProblem("p", 1, 1, f=len, J=len, x0=[1, 2])


def test_a_failing_state_is_reported_not_raised():
    # A residual that turns NaN is a run status, as in the CLI, not an exception.
    p = scalar(f=lambda x, t: np.array([np.nan if t > 0.5 else x[0] - 1.0]))
    r = tvsolve.run(problem=p, stepper="nri")
    assert r.summary.status == "non-finite"
    assert len(r.trace) == r.summary.samples == 52
