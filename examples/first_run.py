"""MNI on the 10x11 system of seed 000 under constant noise, then a problem of your own."""
import numpy as np
import tvsolve

r = tvsolve.run(problem="paper-linear", settings={"m": 10, "n": 11}, stepper="mni",
                gains={"theta": 0.25}, backend="cod", dt=0.01, t0=0.0, tf=10.0,
                noise=["constant:200"], seed=1, window=(1.0, 4.0))
print(r.summary.status, f"MSSRE {r.summary.mssre:.3e}", f"ACTPU {r.summary.actpu:.2e} s")
print("last samples:", r.trace.t[-2:], r.trace.residual[-2:])

# x^2 = 2 + sin t, defined in Python and solved by every stepper.
mine = tvsolve.FunctionProblem("moving-sqrt", rows=1, cols=1, x0=[1.0],
                               f=lambda x, t: np.array([x[0] ** 2 - 2 - np.sin(t)]),
                               J=lambda x, t: np.array([[2 * x[0]]]),
                               f_t=lambda x, t: np.array([-np.cos(t)]))
for stepper in tvsolve.steppers():
    s = tvsolve.run(problem=mine, stepper=stepper, noise=["constant:10"]).summary
    print(f"{stepper:4} {s.status:10} MSSRE {s.mssre:.3e}")
    assert s.status == "completed"
