"""urdf-tracking from Python (through the plugin set), and a model's kinematics callable for
checking: the Jacobian against differences of the forward kinematics."""

import os

import numpy as np
import pytest

import tvsolve

pytestmark = pytest.mark.skipif("urdf" not in tvsolve.features, reason="built without urdfdom")

MODELS = os.path.join(os.path.dirname(__file__), "..", "..", "models")


def model(name):
    return os.path.join(MODELS, name + ".urdf")


def test_run_urdf_tracking_pose():
    result = tvsolve.run(
        problem="urdf-tracking",
        settings={"urdf": model("ur5"), "task": "pose", "path": "circle",
                  "home": "0,-1.2,1.5,-1.9,-1.57,0"},
        stepper="mni", dt=0.001, tf=1.0)
    assert result.summary.status == "completed"
    assert result.summary.mssre < 1e-2


@pytest.mark.parametrize("name,dof", [("ur5", 6), ("iiwa7", 7), ("panda", 7), ("puma560", 6)])
def test_jacobian_is_the_derivative_of_the_kinematics(name, dof):
    chain = tvsolve.UrdfChain(model(name))
    assert chain.dof == dof and len(chain.joint_names) == dof
    rng = np.random.default_rng(3)
    q = rng.uniform(chain.lower, chain.upper)
    J = chain.jacobian(q)
    T = chain.forward_kinematics(q)
    h = 1e-6
    for j in range(dof):
        dq = np.zeros(dof)
        dq[j] = h
        Tp, Tm = chain.forward_kinematics(q + dq), chain.forward_kinematics(q - dq)
        assert np.allclose((Tp[:3, 3] - Tm[:3, 3]) / (2 * h), J[:3, j], atol=1e-8)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T  # dR R^T = [w]x
        assert np.allclose([W[2, 1], W[0, 2], W[1, 0]], J[3:, j], atol=1e-8)


def test_bad_urdf_is_a_value_error(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='r'><link name='a'>")
    with pytest.raises(ValueError, match="not a valid URDF"):
        tvsolve.UrdfChain(str(bad))


def test_reproduce_panda_clover_through_the_urdf_gives_the_dh_numbers():
    # docs/robots.md, "Reproductions through URDF": the `urdf` setting, from Python.
    rows = {"methods": [("MNI", "mni"), ("NRI", "nri")], "conventions": False}
    dh = tvsolve.reproduce("panda-clover", **rows)
    urdf = tvsolve.reproduce("panda-clover", urdf=model("panda"), **rows)
    assert "The arm is read from" in urdf["report"]["markdown"]
    assert "The arm is read from" not in dh["report"]["markdown"]
    assert len(dh["runs"]) == len(urdf["runs"]) == 8
    for a, b in zip(dh["runs"], urdf["runs"]):
        assert (a["level"], a["stepper"], a["noise"]) == (b["level"], b["stepper"], b["noise"])
        assert abs(a["max_error"] - b["max_error"]) <= 1e-10


def square_arm(path):
    """Three revolute joints (yaw, two pitches) and a tip: j3 may move in [0.85, 0.95] only."""
    def joint(name, parent, child, axis, z, lower, upper):
        return (f'<joint name="{name}" type="revolute"><parent link="{parent}"/>'
                f'<child link="{child}"/><origin xyz="0 0 {z}"/><axis xyz="{axis}"/>'
                f'<limit lower="{lower}" upper="{upper}" velocity="2" effort="1"/></joint>')
    path.write_text(
        '<robot name="arm"><link name="base"/><link name="l1"/><link name="l2"/>'
        '<link name="l3"/><link name="tip"/>'
        + joint("j1", "base", "l1", "0 0 1", 0.1, -3, 3)
        + joint("j2", "l1", "l2", "0 1 0", 0.2, -3, 3)
        + joint("j3", "l2", "l3", "0 1 0", 0.25, 0.85, 0.95)
        + '<joint name="e" type="fixed"><parent link="l3"/><child link="tip"/>'
          '<origin xyz="0 0 0.25"/></joint></robot>')
    return str(path)


def test_a_blocking_joint_limit_is_its_own_status(tmp_path):
    settings = {"urdf": square_arm(tmp_path / "arm.urdf"), "home": "0,0.5,0.9",
                "scale": "0.08", "limits": "clamp"}
    r = tvsolve.run(problem="urdf-tracking", settings=settings, stepper="nri", dt=0.01, tf=5.0)
    assert r.summary.status == "joint-limit"
    assert "joint 'j3' at its" in r.summary.message
    assert len(r.trace) == r.summary.samples < 500
    with pytest.raises(ValueError, match="centring"):
        tvsolve.run(problem="urdf-tracking", settings={**settings, "centring": "0.1"},
                    stepper="nri", dt=0.01, tf=1.0)
