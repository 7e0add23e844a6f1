"""The run description through Python's keywords: random descriptions round-trip through the
JSON summary's parameters, a TOML file and the command line of `tvsolve run`, field by field;
every field of the description is a keyword of run() (tests/test_run_description.cpp has the
C++ formats)."""
import json
import math
import random
import subprocess

import pytest

import tvsolve
from conftest import cli_path


def random_keywords(rng):
    texts = ["a b", 'q"uote', "back\\slash", "é→", "x=y", "p%20", "#hash", "-dash"]
    kw = {
        "problem": rng.choice(["paper-linear", "rotation2x2", "grid-linear"]),
        "stepper": rng.choice(["nri", "znn", "mni", "nsn", "zdt"]),
        "backend": rng.choice(["cod", "svd", "cholesky"]),
        "dt": rng.choice([0.01, 1 / 3, 2.5e-7, 10.0]),
        "t0": rng.uniform(-5, 5),
        "tf": rng.uniform(5, 50),
        # Noise specs of real models: the experiment file's reader checks each (issue 23).
        "noise": [rng.choice(["constant:200", "uniform:-1,2", "zero", "linear:0.5,1"])
                  for _ in range(rng.randrange(3))],
        "injection": rng.choice(["scaled", "raw", "squared"]),
        "seed": rng.randrange(2**63),
        "divergence_threshold": rng.choice([1e10, 123.5]),
        "divergence_growth": rng.choice([1e4, 0.0, 77.25]),
        "trace_state": rng.random() < 0.5,
    }
    if rng.random() < 0.5:
        kw["window"] = (rng.uniform(0, 1), rng.uniform(1, 2))
    if rng.random() < 0.5:
        kw["x0"] = [rng.uniform(-1, 1) for _ in range(rng.randrange(1, 4))]
    for key in ("trace", "json", "plot"):
        if rng.random() < 0.5:
            kw[key] = rng.choice(texts) + ".out"
    return kw


def same(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return float(a) == float(b) and math.copysign(1, a) == math.copysign(1, b)
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return a == b


def check_keywords(kw, back, through):
    for key, value in kw.items():
        assert same(back[key], value), f"{key} through {through}: {back[key]!r} != {value!r}"


@pytest.mark.parametrize("seed", range(1, 21))
def test_random_descriptions_round_trip(seed, tmp_path):
    kw = random_keywords(random.Random(seed))
    # JSON: the parameters object, keyed as TOML ('-'), typed as JSON.
    parameters = json.loads(tvsolve.experiment_json(**kw))
    check_keywords(kw, {k.replace("-", "_"): v for k, v in parameters.items()}, "json")
    # TOML: written by experiment_toml, read back by load_experiment.
    toml = tmp_path / "e.toml"
    toml.write_text(tvsolve.experiment_toml(**kw), encoding="utf-8")
    check_keywords(kw, tvsolve.load_experiment(toml), "toml")
    # The command line: `tvsolve run FLAGS --dump F` writes what the flags describe.
    dumped = tmp_path / "d.toml"
    args = [cli_path(), "run", *tvsolve.command_line(**kw), f"--dump={dumped}"]
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode == 0:
        check_keywords(kw, tvsolve.load_experiment(dumped), "command line")
    else:  # the run itself is checked before the dump (an x0 of the wrong size, say)
        assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr


def test_every_field_is_a_keyword():
    parameters = json.loads(tvsolve.experiment_json())
    for key in parameters:
        name = key.replace("-", "_")
        assert name in tvsolve.run.__doc__, f"field {key} is not documented as a keyword of run()"
    with pytest.raises(TypeError, match="did you mean 'dt'"):
        tvsolve.run(dtt=0.1)
