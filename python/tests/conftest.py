"""Helpers of the pytest suite: the C++ CLI beside the module, and its traces."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


# CTest passes the tool it built; by hand, the build tree's. Resolved before a test changes folder.
CLI_PATH = os.path.abspath(os.environ.get("TVSOLVE_CLI", str(ROOT / "build" / "tvsolve")))


def cli_path():
    return CLI_PATH


class Cli:
    """Runs `tvsolve` with an argument vector (no shell), in a scratch folder."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)

    def __call__(self, *args, check=True):
        done = subprocess.run(
            [cli_path(), *map(str, args)], cwd=self.folder, capture_output=True, text=True
        )
        if check and done.returncode != 0:
            raise AssertionError(
                f"tvsolve {' '.join(map(str, args))} exited {done.returncode}:\n"
                f"{done.stdout}{done.stderr}"
            )
        return done

    def trace(self, *args):
        """Runs with --trace and returns the CSV's columns by name, parsed exactly."""
        path = self.folder / "cli-trace.csv"
        self(*args, "--trace", path)
        return read_trace(path)


def read_trace(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.fixture
def cli(tmp_path):
    return Cli(tmp_path)


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # files a test writes land in its own folder
