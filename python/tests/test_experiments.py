"""The experiment functions from Python give the numbers `tvsolve study order` committed."""

import re

import pytest

import tvsolve
from conftest import ROOT

GAINS = {
    "nri": {},
    "znn": {"eta": 0.25},
    "zdt": {"eta": 0.25},
    "mni": {"theta": 0.25},
    "nsn": {"a1": 0.7, "a2": 0.3},
}


def committed_table(name):
    """The MSSRE table of docs/results/NAME.md: {dt: [cell per stepper]} and the stepper order."""
    text = (ROOT / "docs" / "results" / f"{name}.md").read_text()
    header = re.search(r"^\| Δ \(s\) \|(.*)$", text, re.M).group(1)
    steppers = [cell.split()[0] for cell in header.strip(" |").split("|")]
    rows = {}
    for line in re.findall(r"^\| (\d\.\d{3}e[-+]\d\d) \|(.*)$", text, re.M):
        rows[float(line[0])] = [c.strip() for c in line[1].strip(" |").split("|")]
    return steppers, rows


def test_a_sampling_period_sweep_reproduces_the_committed_study():
    steppers, rows = committed_table("study-order-rotation2x2")
    dts = tvsolve.geometric_ladder(0.04, 0.5, 6)
    assert [f"{dt:.3e}" for dt in dts] == [f"{dt:.3e}" for dt in rows]
    problem = tvsolve.problem("rotation2x2")
    for column, stepper in enumerate(steppers):
        study = tvsolve.sweep_sampling_period(
            problem, dts, stepper=stepper, gains=GAINS[stepper], tf=10.0
        )
        ours = [f"{s.mssre:.3e}" for _, s in study["points"]]
        assert ours == [rows[dt][column] for dt in rows], stepper
        assert study["fitted_points"] == 6
    nri = tvsolve.sweep_sampling_period(problem, dts, stepper="nri", tf=10.0)
    assert nri["slope"] == pytest.approx(1.0, abs=0.01)  # NRI is O(dt)


def test_a_noise_sweep_measures_the_sensitivity():
    problem = tvsolve.problem("rotation2x2")
    mags = tvsolve.geometric_ladder(20, 10, 4)  # 20 … 20000: the noise dominates the O(dt) error
    nri = tvsolve.sweep_noise_magnitude(problem, "constant:{}", mags, stepper="nri")
    mni = tvsolve.sweep_noise_magnitude(problem, "constant:{}", mags, stepper="mni")
    assert nri["slope"] == pytest.approx(1.0, abs=0.05)  # NRI's offset grows with the noise
    assert abs(mni["slope"]) < 0.05  # MNI's does not
    with pytest.raises(ValueError, match=r"\{\}"):
        tvsolve.sweep_noise_magnitude(problem, "constant:2", mags)
    fit = tvsolve.fit_log_log([1, 10, 100], [3, 30, 300])
    assert fit["slope"] == pytest.approx(1.0) and fit["points"] == 3
