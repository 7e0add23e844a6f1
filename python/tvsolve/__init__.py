"""tvsolve: Newton-type solvers for time-varying equations f(x, t) = 0 under noise.

    import tvsolve
    r = tvsolve.run(problem="paper-linear", settings={"m": 10, "n": 11}, stepper="mni",
                    gains={"theta": 0.25}, backend="cod", dt=0.01, t0=0.0, tf=10.0,
                    noise=["constant:200"], seed=1, window=(1.0, 4.0))
    r.summary.status, r.summary.mssre, r.summary.actpu   # as `tvsolve run` prints them
    r.trace.k, r.trace.t, r.trace.residual               # numpy arrays, the CLI's trace

The keywords of run() mirror the flags of `tvsolve run`; errors arrive as ValueError (bad
input) or RuntimeError with the CLI's one-line messages. docs/python.md is the guide.
"""

from . import _tvsolve, one_line_errors

one_line_errors.install(_tvsolve)  # before the names are taken: they get the wrapped ones

from ._tvsolve import *  # noqa: E402,F401,F403
from ._tvsolve import __version__, features, shared_libraries  # noqa: F401


def run_file(path, **overrides):
    """Runs a TOML experiment file (docs/toml.md); keywords override its values, as flags do."""
    if "toml" not in features:
        raise RuntimeError(
            "this tvsolve was built without TOML support (install libtomlplusplus-dev and rebuild)"
        )
    kwargs = load_experiment(path)  # noqa: F405
    kwargs.update(overrides)
    return run(**kwargs)  # noqa: F405


def problems():
    """The names of the built-in problems."""
    return builtin_plugins().problems.names()  # noqa: F405


def steppers():
    """The names of the built-in steppers."""
    return builtin_plugins().steppers.names()  # noqa: F405


def backends():
    """The names of the built-in pseudo-inverse backends."""
    return builtin_plugins().backends.names()  # noqa: F405


def disturbances():
    """The names of the built-in noise models (specs NAME:V1,V2,...)."""
    return builtin_plugins().disturbances.names()  # noqa: F405
