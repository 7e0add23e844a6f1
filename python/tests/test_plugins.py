"""Plugin files from Python: tvsolve.load_plugin and Plugins.load (docs/extending.md)."""

import os

import numpy as np
import pytest

import tvsolve


def plugin(variable):
    """A plugin file CTest built and named in the environment; skipped by hand without it."""
    path = os.environ.get(variable)
    if not path:
        pytest.skip(f"{variable} is not set (ctest sets it)")
    return path


def test_load_plugin_runs_the_example_problem_and_leaves_the_builtin_set_alone():
    plugins = tvsolve.load_plugin(plugin("TVSOLVE_EXAMPLE_PLUGIN"))
    assert "breathing-sphere" in plugins.problems
    assert "breathing-sphere" not in tvsolve.builtin_plugins().problems
    assert [s["key"] for s in plugins.problems.schema("breathing-sphere")] == ["radius", "omega"]
    r = tvsolve.run(problem="breathing-sphere", settings={"radius": 2.0, "omega": 3.0},
                    stepper="nri", tf=1.0, plugins=plugins)
    assert r.summary.status == "completed"
    # The run's last residual is the plugin's f at the last state and sample: its problem ran.
    x, t = np.asarray(r.x_final), r.trace.t[-1]
    radius = 2.0 * (1 + np.sin(3.0 * t) / 4)
    f = [x @ x - radius**2, x.sum() - 2.0 * np.sin(3.0 * t)]
    assert np.hypot(*f) == pytest.approx(r.trace.residual[-1], rel=1e-9)

def test_plugins_load_grows_a_set_once_and_its_stepper_is_mni():
    plugins = tvsolve.builtin_plugins()
    path = plugin("TVSOLVE_TEST_KINDS_PLUGIN")
    plugins.load(path)
    plugins.load(path)
    assert len(plugins.files) == 1
    common = dict(problem="paper-linear", tf=1.0, noise=["constant:10"], backend="cod")
    a = tvsolve.run(stepper="plugin-mni", plugins=plugins, **common)
    b = tvsolve.run(stepper="mni", **common)
    assert np.array_equal(a.trace.residual, b.trace.residual)


def test_a_plugin_of_another_version_and_a_non_plugin_are_refused_in_one_line():
    other = plugin("TVSOLVE_TEST_OTHER_VERSION_PLUGIN")
    with pytest.raises(ValueError, match="built against tvsolve 0.0.1") as refused:
        tvsolve.load_plugin(other)
    assert other in str(refused.value) and "\n" not in str(refused.value)
    with pytest.raises(ValueError, match="is not a tvsolve plugin"):
        tvsolve.load_plugin(plugin("TVSOLVE_TEST_NOT_A_PLUGIN"))
    with pytest.raises(ValueError, match="cannot be read"):
        tvsolve.load_plugin("/nonexistent/plugin.so")
