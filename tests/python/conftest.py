"""Shared pieces of the Python package's tests (tests/CMakeLists.txt runs them with pytest, with
PYTHONPATH=build/python: the package as the build made it)."""
import hashlib
import os

import pytest

import standoff


def folder_digest(path):
    """{relative path: sha256} of every file under path: "left exactly as it was"."""
    digest = {}
    for folder, _, files in os.walk(path):
        for name in files:
            full = os.path.join(folder, name)
            with open(full, "rb") as f:
                digest[os.path.relpath(full, path)] = hashlib.sha256(f.read()).hexdigest()
    return digest


NOMINAL_SPEED = 40.0  # uav.v0, m/s: u_v is the commanded airspeed


def hold_course(observation):
    """The simplest law there is: nominal speed, no turn (the UAV flies straight on)."""
    return (NOMINAL_SPEED, 0.0)


@pytest.fixture(scope="session")
def short_run(tmp_path_factory):
    """A 60 s chase with LVFG and a Python law, written to a run folder: (summary, folder)."""
    out = tmp_path_factory.mktemp("short") / "run"
    summary = standoff.run(duration=60, guidance=["lvfg"], laws={"hold": hold_course}, out=out,
                           seed=11, set={"control.warmup_s": 10})
    return summary, out


@pytest.fixture(scope="session")
def standoff_program():
    """The standoff executable of the same build (STANDOFF_PROGRAM, set by tests/CMakeLists.txt)."""
    program = os.environ.get("STANDOFF_PROGRAM")
    if not program:
        pytest.skip("STANDOFF_PROGRAM is not set (run through ctest)")
    return program
