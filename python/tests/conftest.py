"""Shared helpers of the Python tests: the source tree, the tethersim binary
(TETHERSIM_BINARY, set by ctest), and a CLI run."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "examples"))
BINARY = os.environ.get("TETHERSIM_BINARY", os.path.join(ROOT, "build", "tethersim"))


def scene(rel):
    return os.path.join(ROOT, rel)


def cli(*args):
    """Runs the tethersim binary; returns (status, stderr)."""
    p = subprocess.run([BINARY, *args], capture_output=True, text=True)
    return p.returncode, p.stderr


def read(path):
    with open(path, "rb") as f:
        return f.read()


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
