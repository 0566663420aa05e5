"""Shared fixtures of the Python module's tests (run by ctest as python.*, PYTHONPATH=build/python)."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cmpc_binary():
    """The `cmpc` executable of the same build ($CMPC_BINARY, set by ctest)."""
    path = os.environ.get("CMPC_BINARY", str(ROOT / "build" / "cmpc"))
    if not os.path.exists(path):
        pytest.fail(f"no cmpc binary at {path} (set CMPC_BINARY)")
    return path


@pytest.fixture(scope="session")
def run_cli(cmpc_binary):
    """Runs `cmpc ARGS...` from the repository root; returns the CompletedProcess."""
    def run(*args):
        return subprocess.run([cmpc_binary, *map(str, args)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    return run
