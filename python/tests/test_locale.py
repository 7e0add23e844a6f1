"""Issue 23, item 12: a Python that called locale.setlocale(LC_ALL, "") under de_DE.UTF-8 made
every run with a real setting fail ("theta: '0.25' is not a number") and wrote traces with
decimal commas. The run here is made in a child process whose locale is de_DE.UTF-8 (made by
scripts/install-deps.sh; where it is missing the test fails, naming the command)."""

import os
import subprocess
import sys
import textwrap

import tvsolve

CHILD = textwrap.dedent(
    """
    import locale, sys
    import tvsolve
    locale.setlocale(locale.LC_ALL, "de_DE.UTF-8")
    assert locale.localeconv()["decimal_point"] == ",", "the locale writes no comma"
    trace = sys.argv[1]
    r = tvsolve.run(problem="paper-linear", stepper="mni", gains={"theta": 0.25}, dt=0.01,
                    tf=0.5, noise=["uniform:0.5,0.25"], window=(0.25, 0.5), trace=trace)
    assert r.summary.status == "completed", r.summary.message
    assert "t in [0, 0.5)" in r.summary.message, r.summary.message
    assert ", dt 0.01" in r.summary.brief_report(), r.summary.brief_report()
    lines = open(trace).read().splitlines()
    assert lines[0].startswith("k,t,residual"), lines[0]
    assert lines[2].startswith("1,0.01,"), lines[2]
    assert [float(line.split(",")[2]) for line in lines[1:]] == list(r.trace.residual)
    print("ok", r.summary.mssre)
    """
)


def test_a_run_in_a_comma_locale_reads_and_writes_points(tmp_path):
    missing = subprocess.run(
        [sys.executable, "-c", "import locale; locale.setlocale(locale.LC_ALL, 'de_DE.UTF-8')"],
        capture_output=True,
        text=True,
    )
    assert missing.returncode == 0, (
        "the locale de_DE.UTF-8 is missing: run scripts/install-deps.sh "
        "(localedef -i de_DE -f UTF-8 de_DE.UTF-8)"
    )
    # The child imports the module this process imported (a relative PYTHONPATH would not
    # survive a test that changed folder).
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(tvsolve.__file__)))
    child = subprocess.run(
        [sys.executable, "-c", CHILD, str(tmp_path / "trace.csv")],
        capture_output=True,
        text=True,
        env=env,
    )
    assert child.returncode == 0, child.stderr
    assert child.stdout.startswith("ok ")
    # The same run in the C locale: the same MSSRE, bit for bit.
    plain = tvsolve.run(
        problem="paper-linear",
        stepper="mni",
        gains={"theta": 0.25},
        dt=0.01,
        tf=0.5,
        noise=["uniform:0.5,0.25"],
        window=(0.25, 0.5),
    )
    assert child.stdout.split()[1] == repr(plain.summary.mssre)
