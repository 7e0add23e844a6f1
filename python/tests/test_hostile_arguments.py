"""Arguments of the wrong type or value, as a hostile caller gives them (issue 23, items 3 and
21): every one is a TypeError (wrong type) or a ValueError (bad value) of one line naming the
argument, never a crash (None used to reach C++ as a null object and end the process with
SIGSEGV) and never a silently changed value (a complex f used to lose its imaginary part)."""

import numpy as np
import pytest

import tvsolve


def problem():
    return tvsolve.problem("paper-linear")


def reset_stepper():
    s = tvsolve.stepper("mni")
    s.reset(problem())
    return s


def scalar(f=lambda x, t: x * x - 2.0, J=lambda x, t: np.array([[2.0 * x[0]]])):
    return tvsolve.FunctionProblem("sqrt", 1, 1, f=f, J=J, x0=[1.0])


# (call, the exception, a regular expression its message matches)
CASES = {
    # None where an object is expected: each of these was a SIGSEGV.
    "run(problem=None)": (
        lambda: tvsolve.run(problem=None, tf=0.1),
        TypeError,
        r"^problem: expected a problem name or a tvsolve\.Problem, got NoneType$",
    ),
    "simulate(None, s)": (
        lambda: tvsolve.simulate(None, tvsolve.stepper("mni")),
        TypeError,
        r"^problem: expected a tvsolve\.Problem, got NoneType$",
    ),
    "simulate(p, None)": (
        lambda: tvsolve.simulate(problem(), None),
        TypeError,
        r"^stepper: expected a tvsolve\.Stepper, got NoneType$",
    ),
    "Stepper.reset(None)": (
        lambda: tvsolve.stepper("mni").reset(None),
        TypeError,
        r"^problem: expected a tvsolve\.Problem, got NoneType$",
    ),
    # step and residual_norm take no problem: the stepper is bound to the one reset gave it.
    "Stepper.residual_norm(None)": (
        lambda: reset_stepper().residual_norm(None),
        TypeError,
        r"^residual_norm\(\): incompatible function arguments",
    ),
    "Stepper.restore(None)": (
        lambda: reset_stepper().restore(None),
        TypeError,
        r"^state: expected a tvsolve\.StepperState, got NoneType$",
    ),
    "sweep_sampling_period(None, ...)": (
        lambda: tvsolve.sweep_sampling_period(None, [0.01]),
        TypeError,
        r"^problem: expected a tvsolve\.Problem, got NoneType$",
    ),
    "sweep_noise_magnitude(None, ...)": (
        lambda: tvsolve.sweep_noise_magnitude(None, "constant:{}", [1.0]),
        TypeError,
        r"^problem: expected a tvsolve\.Problem, got NoneType$",
    ),
    # Wrong types: "Unable to cast ..." or "'int' object is not iterable" before.
    "run(problem=5)": (
        lambda: tvsolve.run(problem=5, tf=0.1),
        TypeError,
        r"^problem: expected a problem name or a tvsolve\.Problem, got int$",
    ),
    "run(noise=200)": (
        lambda: tvsolve.run(noise=200, tf=0.1),
        TypeError,
        r"^noise: expected a spec such as 'constant:200' or a list of them, got int$",
    ),
    "run(noise=[200])": (
        lambda: tvsolve.run(noise=[200], tf=0.1),
        TypeError,
        r"^noise: expected a spec such as 'constant:200' or a list of them, got int$",
    ),
    "run(dt=True)": (
        lambda: tvsolve.run(dt=True),
        TypeError,
        r"^dt: expected a number, got bool$",
    ),
    "run(seed=-1)": (
        lambda: tvsolve.run(seed=-1, tf=0.1),
        ValueError,
        r"^seed: expected an integer >= 0, got -1$",
    ),
    "run(trace=5)": (
        lambda: tvsolve.run(trace=5, tf=0.1),
        TypeError,
        r"^trace: expected text or a path, got int$",
    ),
    "run(plugins=5)": (
        lambda: tvsolve.run(plugins=5),
        TypeError,
        r"^run\(\): incompatible function arguments; given kwargs: plugins=5; it takes \(",
    ),
    "simulate(noise=5)": (
        lambda: tvsolve.simulate(problem(), tvsolve.stepper("mni"), noise=5, tf=0.1),
        TypeError,
        r"^noise: expected a spec such as 'constant:200' or a list of them, got int$",
    ),
    "Stepper.reset(p, 'ab')": (
        lambda: tvsolve.stepper("mni").reset(problem(), "ab"),
        TypeError,
        r"^x0: expected a sequence of numbers, got str$",
    ),
    "Stepper.step(..., d='x')": (
        lambda: reset_stepper().step(0.0, 0.01, "x"),
        TypeError,
        r"^d: expected a sequence of numbers, got str$",
    ),
    "Problem.evaluate(None, 0)": (
        lambda: problem().evaluate(None, 0.0),
        TypeError,
        r"^evaluate\(\): incompatible function arguments; given .*, None, 0\.0; it takes \(",
    ),
    "StepperState(x=None)": (
        lambda: tvsolve.StepperState("mni", None, 0, {}),
        TypeError,
        r"^__init__\(\): incompatible constructor arguments; given 'mni', None, 0, \{\}",
    ),
    "disturbance(5)": (
        lambda: tvsolve.disturbance(5),
        TypeError,
        r"^noise: expected a spec such as 'constant:200' or a list of them, got int$",
    ),
    "Disturbance.evaluate(m=-1)": (
        lambda: tvsolve.disturbance("constant:1").evaluate(0, 0.0, -1),
        ValueError,
        r"^m = -1 must be >= 1$",
    ),
    "FunctionProblem(exact=5)": (
        lambda: tvsolve.FunctionProblem("a", 1, 1, f=len, J=len, exact=5),
        TypeError,
        r"^problem 'a': exact must be callable as exact\(t\) or None$",
    ),
    "FunctionProblem(f=None)": (
        lambda: tvsolve.FunctionProblem("a", 1, 1, f=None, J=len),
        TypeError,
        r"^problem 'a': f must be callable as f\(x, t\)$",
    ),
    "add_problem(settings=5)": (
        lambda: tvsolve.builtin_plugins().add_problem("x", len, settings=5),
        TypeError,
        r"^settings: expected a dict \{key: default\}, got int$",
    ),
    "reproduce_table1(methods=5)": (
        lambda: tvsolve.reproduce_table1(methods=5),
        TypeError,
        r"^methods: expected \[\(label, stepper\), \.\.\.\], got int$",
    ),
    "reproduce_table1(methods=[('MNI',)])": (
        lambda: tvsolve.reproduce_table1(methods=[("MNI",)]),
        TypeError,
        r"^methods: expected \[\(label, stepper\), \.\.\.\], got tuple$",
    ),
    "order_study(window=5)": (
        lambda: tvsolve.order_study(window=5),
        TypeError,
        r"^window: expected a sequence of numbers, got int$",
    ),
    "order_study(progress=5)": (
        lambda: tvsolve.order_study(progress=5),
        TypeError,
        r"^progress: expected a callable progress\(done, total\) or None, got int$",
    ),
    # Item 21: a complex value from a Python problem was cast to its real part.
    "complex f": (
        lambda: tvsolve.run(problem=scalar(f=lambda x, t: x * x - 2.0 + 1e-3j), stepper="nri"),
        ValueError,
        r"^problem 'sqrt': f\(x, t\) returned complex values \(dtype complex128\); f, J and f_t "
        r"are real",
    ),
    "complex J": (
        lambda: tvsolve.run(
            problem=scalar(J=lambda x, t: np.array([[2.0 * x[0] + 0j]])), stepper="nri"
        ),
        ValueError,
        r"^problem 'sqrt': J\(x, t\) returned complex values",
    ),
    "complex J, a list": (
        lambda: tvsolve.run(problem=scalar(J=lambda x, t: [[2.0 * x[0] + 0j]]), stepper="nri"),
        ValueError,
        r"^problem 'sqrt': J\(x, t\) returned complex values",
    ),
    "complex setting": (
        lambda: tvsolve.run(gains={"theta": 0.25 + 0j}, tf=0.1),
        TypeError,
        r"^gains\['theta'\]: expected a number, text or a list of numbers, got complex$",
    ),
    "boolean f": (
        lambda: tvsolve.run(problem=scalar(f=lambda x, t: np.array([True])), stepper="nri"),
        ValueError,
        r"^problem 'sqrt': f\(x, t\) returned an array of dtype bool, not of numbers$",
    ),
    # Counts of the helper functions, bounded before anything is held (item 6).
    "geometric_ladder(count=10**6)": (
        lambda: tvsolve.geometric_ladder(1.0, 1.0000001, 10**6),
        ValueError,
        r"^geometric ladder: count = 1000000 is more than the 100000 rungs a ladder may have$",
    ),
    "geometric_ladder to inf": (
        lambda: tvsolve.geometric_ladder(1.0, 2.0, 2000),
        ValueError,
        r"^geometric ladder: rung 2000 of 1 \* 2\^i is inf, not a positive finite number$",
    ),
    "sweep_sampling_period of 1e13 samples": (
        lambda: tvsolve.sweep_sampling_period(problem(), [1e-9], tf=1e4),
        ValueError,
        r"^sweep of 1 values of dt asks for 1e\+13 samples \(1 runs of 1e\+13\), more than the "
        r"limit of 1e\+10",
    ),
    "load_experiment('.')": (
        lambda: tvsolve.load_experiment("."),
        ValueError,
        r"^cannot read experiment file '\.': it is a directory$",
    ),
    "load_experiment('/dev/zero')": (
        lambda: tvsolve.load_experiment("/dev/zero"),
        ValueError,
        r"^cannot read experiment file '/dev/zero': it is a device$",
    ),
    "sweep_noise_magnitude of 1e11 samples": (
        lambda: tvsolve.sweep_noise_magnitude(
            problem(), "constant:{}", [1.0] * 100, dt=1e-6, tf=1e3
        ),
        ValueError,
        r"^sweep of 100 noise magnitudes asks for 1e\+11 samples",
    ),
}


@pytest.mark.parametrize("case", CASES)
def test_a_hostile_argument_is_refused_in_one_line(case):
    call, kind, message = CASES[case]
    with pytest.raises(Exception) as caught:
        call()
    # The class exactly: a RuntimeError or a subclass chosen by pybind11 is not what is promised.
    assert type(caught.value) is kind, (case, type(caught.value), str(caught.value))
    text = str(caught.value)
    assert "\n" not in text, (case, text)
    assert caught.match(message), (case, text)


def test_the_one_line_form_keeps_what_was_given_and_what_is_taken():
    from tvsolve.one_line_errors import one_line

    text = (
        "f(): incompatible function arguments. The following argument types are supported:\n"
        "    1. (x: int) -> int\n    2. (x: str) -> int\n\nInvoked with: None"
    )
    assert one_line(text) == (
        "f(): incompatible function arguments; given None; it takes (x: int) -> int or "
        "(x: str) -> int"
    )


def test_a_real_array_from_a_callback_still_runs():
    # The dtype check refuses complex, text and booleans, not integers or lists of floats.
    p = scalar(f=lambda x, t: [x[0] * x[0] - 2.0], J=lambda x, t: np.array([[2]]) * x[0])
    assert tvsolve.run(problem=p, stepper="nri", tf=1.0).summary.status == "completed"
