"""Steppers stepped by hand, saved and restored; the registries as `tvsolve list` shows them;
disturbances with the CLI's specs; the progress bar on a terminal; Ctrl-C."""

import gc
import os
import pickle
import pty
import re
import signal
import subprocess
import threading

import numpy as np
import pytest

import tvsolve
from conftest import cli_path


def stepped(stepper, problem, samples, dt=0.01, start=0, noise=None):
    """Steps by hand as simulate() does: d_k = dt * omega_k (scaled injection)."""
    residuals = []
    for k in range(start, samples):
        d = None if noise is None else dt * noise.evaluate(k, k * dt, problem.rows)
        residuals.append(stepper.step(k * dt, dt, d).residual_norm)
    return np.array(residuals)


@pytest.mark.parametrize(
    "name,gains", [("mni", {"theta": 0.3}), ("nsn", {}), ("zdt", {}), ("nri", {})]
)
def test_stepping_by_hand_is_simulate(name, gains):
    problem = tvsolve.problem("random-smooth", {"m": 3, "n": 5})
    noise = tvsolve.disturbance(["constant:2", "uniform:0,1"], seed=3)
    s = tvsolve.stepper(name, gains)
    r = tvsolve.simulate(problem, s, noise=noise, tf=1.0)
    again = tvsolve.stepper(name, gains)
    again.reset(problem)
    by_hand = stepped(again, problem, 99, noise=noise)
    np.testing.assert_array_equal(by_hand, r.trace.residual[:99])
    assert again.steps == 99


@pytest.mark.parametrize("name", tvsolve.steppers())
def test_restore_continues_exactly_where_save_stopped(name):
    problem = tvsolve.problem("paper-linear", {"m": 4, "n": 6})
    noise = tvsolve.disturbance("constant:50")
    whole = tvsolve.stepper(name)
    whole.reset(problem)
    reference = stepped(whole, problem, 300, noise=noise)

    first = tvsolve.stepper(name)
    first.reset(problem)
    stepped(first, problem, 120, noise=noise)
    state = pickle.loads(pickle.dumps(first.save()))  # a state survives pickling
    assert state.stepper == name and state.steps == 120
    second = tvsolve.stepper(name)
    second.reset(problem)
    second.restore(state)
    rest = stepped(second, problem, 300, start=120, noise=noise)
    np.testing.assert_array_equal(rest, reference[120:])
    np.testing.assert_array_equal(second.x, whole.x)


def test_a_stepper_is_bound_to_its_problem_at_reset():
    nri = tvsolve.stepper("nri")
    with pytest.raises(RuntimeError, match="reset"):
        nri.step(0.0, 0.01, None)
    with pytest.raises(RuntimeError, match="reset"):
        nri.residual_norm(0.0)
    problem = tvsolve.problem("rotation2x2")
    reference = tvsolve.stepper("nri")
    reference.reset(problem)
    expected = [reference.step(k * 0.01, 0.01, None).residual_norm for k in range(5)]
    nri.reset(tvsolve.problem("rotation2x2"))  # no other reference: the stepper keeps it alive
    gc.collect()
    assert [nri.step(k * 0.01, 0.01, None).residual_norm for k in range(5)] == expected


def test_restore_refuses_another_rule_state():
    problem = tvsolve.problem("rotation2x2")
    mni = tvsolve.stepper("mni")
    mni.reset(problem)
    nri = tvsolve.stepper("nri")
    nri.reset(problem)
    with pytest.raises(ValueError, match="mni"):
        nri.restore(mni.save())
    parts = {k: np.zeros(7) for k in mni.save().parts}
    with pytest.raises(ValueError):
        mni.restore(tvsolve.StepperState("mni", np.zeros(2), 0, parts))


def test_registries_are_what_tvsolve_list_shows():
    listing = subprocess.run(
        [cli_path(), "list"], capture_output=True, text=True, check=True
    ).stdout
    plugins = tvsolve.builtin_plugins()
    for registry in (plugins.problems, plugins.steppers, plugins.backends, plugins.disturbances):
        assert registry.names()
        for name in registry:
            assert f"  {name} — {registry.description(name)}\n" in listing
            for s in registry.schema(name):
                default = s["default"] if s["default"] is not None else "none"
                assert re.search(
                    rf"\n      {re.escape(s['key'])} \(.*default {re.escape(default)}\) — "
                    rf"{re.escape(s['help'])}\n",
                    listing,
                ), (name, s)
    # The five rules of the seeds; optional layers (the ceres stepper) may add more.
    assert {"mni", "nri", "nsn", "zdt", "znn"} <= set(tvsolve.steppers())
    assert "paper-linear" in tvsolve.problems() and "cod" in tvsolve.backends()
    assert "constant" in tvsolve.disturbances()


def test_disturbances_are_the_cli_specs():
    d = tvsolve.disturbance(["constant:200", "linear:2,1"])
    np.testing.assert_array_equal(d.evaluate(3, 0.5, 2), [200 + 2 * 0.5 + 1] * 2)
    u = tvsolve.disturbance("uniform:0,1", seed=9)
    np.testing.assert_array_equal(
        u.evaluate(5, 0.05, 4), tvsolve.disturbance("uniform:0,1", seed=9).evaluate(5, 0.05, 4)
    )
    assert not np.array_equal(
        u.evaluate(5, 0.05, 4), tvsolve.disturbance("uniform:0,1", seed=8).evaluate(5, 0.05, 4)
    )
    with pytest.raises(ValueError, match="unknown noise 'konstant'"):
        tvsolve.disturbance("konstant:1")


def test_a_terminal_sees_a_progress_bar_and_a_pipe_does_not():
    args = [cli_path(), "run", "--tf", "40", "--dt", "0.0001", "--stepper", "nri"]
    leader, follower = pty.openpty()
    done = subprocess.run(
        args, stdout=subprocess.PIPE, stderr=follower, env={**os.environ, "TERM": "xterm"}
    )
    os.close(follower)
    shown = b""
    try:
        while chunk := os.read(leader, 65536):
            shown += chunk
    except OSError:  # the pty is closed once read to the end
        pass
    os.close(leader)
    assert done.returncode == 0
    assert (
        b"\r" in shown and b"samples/s" in shown and b"ETA" in shown and b"/400000 samples" in shown
    )
    assert shown.endswith(b"\r\x1b[K")  # the bar erases itself
    piped = subprocess.run(args, capture_output=True)
    assert b"\r" not in piped.stderr + piped.stdout and piped.stderr == b""


def test_ctrl_c_stops_a_long_run_with_keyboard_interrupt():
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        tvsolve.run(tf=1e4, dt=1e-3, stepper="nri")  # 10^7 samples: minutes if not stopped
    timer.join()


def test_the_version_and_options_are_the_cli_ones():
    shown = subprocess.run([cli_path(), "--version"], capture_output=True, text=True, check=True)
    lines = shown.stdout.splitlines()
    assert lines[0] == f"tvsolve {tvsolve.__version__}"
    assert "python" in tvsolve.features
    # The module links the same static layers as the CLI beside it (the CLI lists python too).
    assert lines[1] == "libraries: " + ("shared" if tvsolve.shared_libraries else "static")
    assert lines[2].startswith("code: portable (") or lines[2].startswith("code: native (")
    assert set(lines[3].removeprefix("options on: ").split()) == set(tvsolve.features)


def test_a_plugin_set_of_ones_own_reaches_run_and_keeps_the_builtin_set_whole():
    plugins = tvsolve.builtin_plugins()  # a copy
    made = []

    def scaled_rotation(scale=1.0, name="rot"):
        made.append((scale, name))
        return tvsolve.problem("rotation2x2")

    plugins.add_problem("scaled", scaled_rotation, settings={"scale": 1.0, "name": "rot"})
    plugins.add_stepper("calm-mni", "mni", gains={"theta": 0.5})
    assert "scaled" in plugins.problems and "calm-mni" in plugins.steppers
    assert "scaled" not in tvsolve.builtin_plugins().problems
    r = tvsolve.run(problem="scaled", settings={"scale": 2.5}, stepper="calm-mni", tf=1,
                    plugins=plugins)
    assert r.summary.status == "completed" and made == [(2.5, "rot")]
    direct = tvsolve.run(problem="rotation2x2", stepper="mni", gains={"theta": 0.5}, tf=1)
    assert r.summary.mssre == direct.summary.mssre  # the preset's gains, bit for bit
    with pytest.raises(ValueError, match="scale: 'x' is not a number"):
        tvsolve.run(problem="scaled", settings={"scale": "x"}, plugins=plugins)
    with pytest.raises(ValueError, match="theta"):
        plugins.add_stepper("bad", "mni", gains={"theta": 7})
