"""Two of the built-in problems written in numpy as tvsolve.FunctionProblem: templates for a
problem of your own, and the Python side of the tests and of python/bench/callback_cost.py.

    from tvsolve.numpy_problems import paper_linear
    tvsolve.run(problem=paper_linear(10, 11), stepper="mni", noise=["constant:200"])
"""
import numpy as np

from ._tvsolve import FunctionProblem


def paper_linear(m=10, n=11):
    """Seed 000's system (eq. 28), as the built-in "paper-linear": f = P(t) x - q(t), J = P(t),
    f_t = P'(t) x - q'(t), with P_ab = a + sin t (a = b), cos t / (a - b) (a > b),
    sin t / (a - b) (a < b) and q_a = cos t (a odd), sin t (a even), a and b counted from 1."""
    a = np.arange(1, m + 1)[:, None]
    b = np.arange(1, n + 1)[None, :]
    with np.errstate(divide="ignore"):
        inv = np.where(a == b, 0.0, 1.0 / (a - b))
    lower, diag = a > b, a == b
    odd = np.arange(1, m + 1) % 2 == 1

    def P(t):
        return np.where(diag, a + np.sin(t), np.where(lower, np.cos(t), np.sin(t)) * inv)

    def P_dot(t):
        return np.where(diag, np.cos(t), np.where(lower, -np.sin(t), np.cos(t)) * inv)

    return FunctionProblem(
        "paper-linear (python)",
        m,
        n,
        f=lambda x, t: P(t) @ x - np.where(odd, np.cos(t), np.sin(t)),
        J=lambda x, t: P(t),
        f_t=lambda x, t: P_dot(t) @ x - np.where(odd, -np.sin(t), np.cos(t)),
    )


def rotation2x2():
    """The built-in "rotation2x2": A(t) x = b(t), A = [sin t, cos t; -cos t, sin t],
    b = [sin 2t; cos 2t]."""

    def A(t):
        return np.array([[np.sin(t), np.cos(t)], [-np.cos(t), np.sin(t)]])

    def A_dot(t):
        return np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])

    return FunctionProblem(
        "rotation2x2 (python)",
        2,
        2,
        f=lambda x, t: A(t) @ x - np.array([np.sin(2 * t), np.cos(2 * t)]),
        J=lambda x, t: A(t),
        f_t=lambda x, t: A_dot(t) @ x - np.array([2 * np.cos(2 * t), -2 * np.sin(2 * t)]),
    )
