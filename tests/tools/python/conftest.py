"""Shared fixtures of the Python module's tests (tests/tools/python/CMakeLists.txt sets the
environment: PYTHONPATH=build/python, BIFURC=build/bin/bifurc, BIFURC_SOURCE_DIR)."""

import json
import os
import subprocess

import pytest

SOURCE = os.environ.get("BIFURC_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "../../..")))
BIFURC = os.environ.get("BIFURC", os.path.join(SOURCE, "build/bin/bifurc"))
DEFAULT = os.path.join(SOURCE, "scenarios/default.yaml")
# A short sweep (about 25 frames): seconds, not tens of seconds, per run.
SHORT = {"scan.length_mm": 40}
SHORT_SET = [f"{k}={v}" for k, v in SHORT.items()]


def cli(*args, check=True):
    """Runs build/bin/bifurc; returns the CompletedProcess."""
    p = subprocess.run([BIFURC, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"bifurc {' '.join(args)}: exit {p.returncode}: {p.stderr}")
    return p


def load_json(path):
    with open(path) as f:
        return json.load(f)


@pytest.fixture(scope="session")
def bifurc():
    import bifurc as module
    return module
