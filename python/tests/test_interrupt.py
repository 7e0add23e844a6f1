"""Issue 23, item 7: Ctrl-C during a long run. The run used to ask Python for pending signals
every 1024 samples, minutes at 10^5 unknowns or more; it now asks every 50 ms of the run
(SimulateOptions::poll), so KeyboardInterrupt arrives after the sample in progress, carrying
the run so far (`.result`), and the trace file holds the samples computed."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import tvsolve

CHILD = textwrap.dedent(
    """
    import sys
    import tvsolve
    print("go", flush=True)
    try:
        tvsolve.run(problem="grid-linear", settings={"n": 100000}, backend="cg", dt=0.01,
                    tf=100.0, trace=sys.argv[1])
        print("completed", flush=True)
    except KeyboardInterrupt as stop:
        r = stop.result
        print("interrupted", r.summary.status, len(r.trace), r.trace.k[-1] if len(r.trace) else -1,
              flush=True)
    """
)


def test_ctrl_c_stops_a_long_run_with_the_trace_so_far(tmp_path):
    trace = tmp_path / "trace.csv"
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(tvsolve.__file__)))
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD, str(trace)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    assert child.stdout.readline().strip() == "go"
    time.sleep(1.0)  # into run(): a SIGINT before it is Python's own KeyboardInterrupt
    # Whenever it arrives (during the setup or a sample), the first poll of the run sees it.
    child.send_signal(signal.SIGINT)
    # 10^4 samples of about 0.1 s each: polled every 1024 samples, the run would go on for
    # minutes past this bound (a guard against a hang, not a measurement).
    out, err = child.communicate(timeout=120)
    assert child.returncode == 0, err
    words = out.split()
    assert words[:2] == ["interrupted", "interrupted"], out + err
    samples = int(words[2])
    assert samples < 10000
    rows = trace.read_text().splitlines()
    assert rows[0].startswith("k,t,residual")
    assert len(rows) == samples + 1
    if samples:
        assert rows[-1].startswith(words[3] + ",")


# The studies ask inside each run (every 50 ms), and after each run. Each child would compute
# for minutes uninterrupted: the timeout below fails a Ctrl-C seen only at the end.
COMPUTATIONS = {
    "order_study": "tvsolve.order_study(steppers=['nri', 'mni'], tf=50000.0, count=6)",
    "noise_study": "tvsolve.noise_study(steppers=['nri', 'mni'], dt=0.0001, tf=20000.0)",
}

# The call is written into the child's text: a KeyboardInterrupt out of eval() would make
# Python 3.11 end the process by SIGINT at exit, even when caught (PyRun_StringFlags).
COMPUTATION_CHILD = textwrap.dedent(
    """
    import tvsolve
    print("go", flush=True)
    try:
        CALL
        print("completed", flush=True)
    except KeyboardInterrupt as stop:
        print("interrupted", hasattr(stop, "result"), flush=True)
    """
)


@pytest.mark.parametrize("name", sorted(COMPUTATIONS))
def test_ctrl_c_stops_a_study_or_a_reproduction(name):
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(tvsolve.__file__)))
    child = subprocess.Popen(
        [sys.executable, "-c", COMPUTATION_CHILD.replace("CALL", COMPUTATIONS[name])],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    assert child.stdout.readline().strip() == "go"
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    assert child.returncode == 0, out + err
    assert out.split() == ["interrupted", "False"], out + err


def test_ctrl_c_stops_a_reproduction_after_the_run_in_progress():
    calls = []

    def interrupt_once(done, total):
        calls.append(done)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C between two runs

    with pytest.raises(KeyboardInterrupt):
        tvsolve.reproduce_serial_butterfly(progress=interrupt_once)
    # Asked before the next progress call, after the next run: no run after that.
    assert calls == [1]
