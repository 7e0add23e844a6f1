"""tvsolve.run(...) against `tvsolve run` on the same inputs: the same numbers, bit for bit."""

import json

import numpy as np
import pytest

import tvsolve


def flags_of(
    problem="paper-linear",
    settings=None,
    stepper="mni",
    gains=None,
    backend="cod",
    dt=0.01,
    t0=0.0,
    tf=10.0,
    noise=(),
    seed=1,
    window=None,
    injection="scaled",
):
    """The `tvsolve run` flags of a tvsolve.run(...) call: the keywords mirror them."""
    args = [
        "run",
        "--problem",
        problem,
        "--stepper",
        stepper,
        "--backend",
        backend,
        "--dt",
        repr(dt),
        "--t0",
        repr(t0),
        "--tf",
        repr(tf),
        "--noise.seed",
        seed,
        "--injection",
        injection,
    ]
    for spec in noise:
        args += ["--noise", spec]
    for key, value in {**(settings or {}), **(gains or {})}.items():
        args += ["--set", f"{key}={value}"]
    if window is not None:
        args += ["--window", f"{window[0]!r},{window[1]!r}"]
    return args


def check_same_trace(result, trace):
    np.testing.assert_array_equal(result.trace.k, trace["k"].astype(np.int64))
    np.testing.assert_array_equal(result.trace.t, trace["t"])
    np.testing.assert_array_equal(result.trace.residual, trace["residual"])


def test_the_issue_call_gives_the_cli_numbers(cli):
    r = tvsolve.run(
        problem="paper-linear",
        settings={"m": 10, "n": 11},
        stepper="mni",
        gains={"theta": 0.25},
        backend="cod",
        dt=0.01,
        t0=0.0,
        tf=10.0,
        noise=["constant:200"],
        seed=1,
        window=(1.0, 4.0),
    )
    flags = flags_of(
        settings={"m": 10, "n": 11},
        gains={"theta": 0.25},
        noise=["constant:200"],
        window=(1.0, 4.0),
    )
    trace = cli.trace(*flags, "--json", "s.json")
    summary = json.loads((cli.folder / "s.json").read_text())
    assert r.summary.status == summary["status"] == "completed"
    assert r.summary.mssre == summary["mssre"]  # JSON numbers round-trip exactly
    assert r.summary.window == tuple(summary["window"]) == (1.0, 4.0)
    assert r.summary.steps == summary["steps"] == 999
    assert r.summary.actpu > 0
    assert len(r.trace) == 1000
    check_same_trace(r, trace)
    # The MSSRE is the maximum of the trace over the window.
    inside = (r.trace.t >= 1.0) & (r.trace.t < 4.0)
    assert r.summary.mssre == r.trace.residual[inside].max()


@pytest.mark.parametrize(
    "stepper,gains",
    [
        ("nri", {}),
        ("znn", {"eta": 0.5}),
        ("zdt", {"eta": 0.3}),
        ("mni", {"theta": 0.4}),
        ("nsn", {"a1": 0.7, "a2": 0.3}),
    ],
)
@pytest.mark.parametrize(
    "problem,settings,noise",
    [
        ("rotation2x2", {}, ["linear:2,1"]),
        ("random-smooth", {"m": 3, "n": 5, "seed": 4}, ["uniform:0,1", "constant:3"]),
        ("puma560-tricuspid", {"T": 2.0}, ["gaussian:0,0.1"]),
    ],
)
def test_every_stepper_matches_the_cli(cli, stepper, gains, problem, settings, noise):
    kwargs = dict(
        problem=problem,
        settings=settings,
        stepper=stepper,
        gains=gains,
        dt=0.005,
        tf=2.0,
        noise=noise,
        seed=11,
    )
    r = tvsolve.run(**kwargs)
    check_same_trace(r, cli.trace(*flags_of(**kwargs)))


def test_states_match_the_cli_trace_state(cli):
    kwargs = dict(
        problem="random-smooth",
        settings={"m": 2, "n": 4},
        stepper="nsn",
        tf=1.0,
        noise=["uniform:1,2"],
        seed=5,
    )
    r = tvsolve.run(states=True, **kwargs)
    trace = cli.trace(*flags_of(**kwargs), "--trace-state")
    assert r.trace.x.shape == (100, 4)
    for i in range(4):
        np.testing.assert_array_equal(r.trace.x[:, i], trace[f"x{i}"])
    np.testing.assert_array_equal(r.x_final, r.trace.x[-1])


def test_trace_keyword_writes_the_cli_file(cli):
    kwargs = dict(stepper="znn", tf=1.0, noise=["constant:5"])
    tvsolve.run(trace="py.csv", **kwargs)
    cli(*flags_of(**kwargs), "--trace", "cli.csv")
    assert (cli.folder / "py.csv").read_bytes() == (cli.folder / "cli.csv").read_bytes()


def test_squared_injection_matches_the_cli_and_the_raw_rule(cli):
    # Delta = 1/128: omega * Delta^2 under squared is, bit for bit, raw injection of that product.
    kwargs = dict(stepper="zdt", dt=1 / 128, tf=2.0, noise=["uniform:16384,4096"], injection="squared")
    r = tvsolve.run(**kwargs)
    check_same_trace(r, cli.trace(*flags_of(**kwargs)))
    raw = tvsolve.run(stepper="zdt", dt=1 / 128, tf=2.0, noise=["uniform:1,0.25"], injection="raw")
    np.testing.assert_array_equal(r.trace.residual, raw.trace.residual)
    scaled = tvsolve.run(stepper="zdt", dt=1 / 128, tf=2.0, noise=["uniform:1,0.25"])
    assert scaled.summary.mssre != r.summary.mssre


def test_a_run_that_stops_early_keeps_its_samples(cli):
    r = tvsolve.run(stepper="nri", injection="raw", noise=["linear:1e12,0"])
    assert r.summary.status == "diverged"
    assert "exceeds" in r.summary.message
    done = cli(
        "run",
        "--stepper",
        "nri",
        "--injection",
        "raw",
        "--noise",
        "linear:1e12,0",
        "--trace",
        "d.csv",
        check=False,
    )
    assert done.returncode == 3
    assert len(r.trace) == r.summary.samples == sum(1 for _ in open(cli.folder / "d.csv")) - 1


BAD_INPUTS = [
    (dict(stepper="mni", gains={"theta": 1.5}), ["--stepper", "mni", "--theta", "1.5"]),
    (dict(dt=0.0), ["--dt", "0"]),
    (dict(noise=["constant:x"]), ["--noise", "constant:x"]),
    (dict(x0=[1, 2]), ["--x0", "1,2"]),
    (dict(stepper="foo"), ["--stepper", "foo"]),
    (dict(backend="qr"), ["--backend", "qr"]),
    (dict(problem="paper-linear", settings={"m": 0}), ["--m", "0"]),
    (dict(window=(3.0, 1.0)), ["--window", "3,1"]),
    (dict(problem="papr-linear"), ["--problem", "papr-linear"]),
    (dict(gains={"thetaa": 0.2}), ["--set", "thetaa=0.2"]),
    (dict(injection="rw"), ["--injection", "rw"]),
    (dict(injection="cubed"), ["--injection", "cubed"]),
]


@pytest.mark.parametrize("kwargs,flags", BAD_INPUTS)
def test_errors_are_value_errors_with_the_cli_message(cli, kwargs, flags):
    with pytest.raises(ValueError) as error:
        tvsolve.run(**kwargs)
    done = cli("run", *flags, check=False)
    assert done.returncode == 2
    line = done.stderr.strip()
    assert line.count("\n") == 0
    assert line.startswith("tvsolve: error: ")
    message = str(error.value)
    if "thetaa" in kwargs.get("gains", {}):
        # The CLI's flat --set is placed by assign_settings; gains= goes to the stepper alone.
        assert (
            message
            == "stepper 'mni' has no setting 'thetaa' (did you mean 'theta'?); it takes: theta, "
            "accumulator_limit"
        )
        assert "did you mean 'theta'" in line
    else:  # the CLI names its flag (--injection), Python its keyword (injection)
        assert message == line[len("tvsolve: error: ") :].replace("--", "", 1) or message == line[
            len("tvsolve: error: ") :
        ]


def test_wrong_python_types_are_type_errors():
    with pytest.raises(TypeError, match=r"settings\['m'\]: expected a number"):
        tvsolve.run(settings={"m": object()})
    with pytest.raises(TypeError, match="noise: expected a spec"):
        tvsolve.run(noise=[200])
    with pytest.raises(TypeError, match="gains: expected a dict"):
        tvsolve.run(gains=0.25)


def test_numpy_numbers_and_lists_are_settings(cli):
    kwargs = dict(
        problem="puma560-tricuspid",
        settings={"T": np.float64(2.0), "q0": np.array([0.1, 0.2, 0.3, 0.0, 0.5, 0.0])},
        tf=1.0,
    )
    r = tvsolve.run(**kwargs)
    flags = flags_of(
        problem="puma560-tricuspid", settings={"T": 2.0, "q0": "0.1,0.2,0.3,0,0.5,0"}, tf=1.0
    )
    check_same_trace(r, cli.trace(*flags))
    assert (
        tvsolve.run(problem="random-smooth", settings={"m": np.int64(2), "n": 3}).summary.status
        == "completed"
    )


@pytest.mark.skipif("toml" not in tvsolve.features, reason="built without toml++")
def test_a_toml_file_runs_as_in_the_cli(cli, tmp_path):
    example = tvsolve_root() / "examples" / "table1-mni-constant.toml"
    r = tvsolve.run_file(example, trace="py.csv")
    cli("run", example, "--trace", "cli.csv")
    assert (cli.folder / "py.csv").read_bytes() == (cli.folder / "cli.csv").read_bytes()
    assert f"{r.summary.mssre:.3e}" == "2.052e-03"
    kwargs = tvsolve.load_experiment(example)
    assert kwargs["settings"] == {"m": "10", "n": "11"} and kwargs["window"] == (1.0, 4.0)
    (tmp_path / "bad.toml").write_text('stepper = "mni"\nstepr = "nri"\n')
    with pytest.raises(
        ValueError, match=r"bad.toml:2:1: unknown key 'stepr' \(did you mean 'stepper'\?\)"
    ):
        tvsolve.run_file(tmp_path / "bad.toml")


def tvsolve_root():
    from conftest import ROOT

    return ROOT


def test_the_table1_example_prints_the_reproduction_numbers(tmp_path):
    """examples/table1_row.py gives the MSSRE that `tvsolve reproduce table1` committed."""
    import os
    import re
    import subprocess
    import sys

    root = tvsolve_root()
    # The example imports the module this suite tests, wherever it was found.
    env = {
        **os.environ,
        "PYTHONPATH": os.path.dirname(os.path.dirname(tvsolve.__file__)),
        "MPLBACKEND": "Agg",
    }
    done = subprocess.run(
        [
            sys.executable,
            root / "examples" / "table1_row.py",
            "--stepper",
            "nri",
            "--out",
            tmp_path / "row.png",
        ],
        capture_output=True,
        text=True,
        check=True,
        env=env,
    )
    ours = re.findall(r"^\S.*?\s+(\d\.\d{3}e[-+]\d\d)\s+\d\.\d{3}e[-+]\d\d$", done.stdout, re.M)
    table = (root / "docs" / "results" / "table1.md").read_text()
    before = table[table.index("before P(t) nears singularity") :]
    row = re.search(r"^\| 0\.01 \| NRI \|(.*)$", before, re.M).group(1)
    assert ours == re.findall(r"\*\*(\S+)\*\*", row)
    assert (tmp_path / "row.png").read_bytes()[1:4] == b"PNG"


def test_a_fold_is_its_own_status_as_in_the_cli(cli):
    settings = {"n": 100}
    r = tvsolve.run(problem="bratu-classic", settings=settings, stepper="nri")
    assert r.summary.status == "fold"
    assert "lambda = " in r.summary.message
    done = cli(
        "run", "--problem", "bratu-classic", "--set", "n=100", "--stepper", "nri",
        "--json", "fold.json", check=False,
    )
    assert done.returncode == 9
    summary = json.loads((cli.folder / "fold.json").read_text())
    assert summary["status"] == "fold"
    assert summary["exit_code"] == 9
    assert "lambda = " in summary["message"]
    assert len(r.trace) == r.summary.samples
