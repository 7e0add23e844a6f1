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
