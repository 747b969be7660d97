"""Shared by the Python tests: the `lipwalk` binary of the same build (LIPWALK_BINARY, set by
ctest) and helpers to run it. PYTHONPATH=<build>/python makes `import lipwalk` the build's."""

import csv
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def binary():
    path = os.environ.get("LIPWALK_BINARY")
    if not path:
        pytest.skip("LIPWALK_BINARY is not set (run through ctest)")
    return path


def run_cli(*args, check=True):
    result = subprocess.run([binary(), *args], capture_output=True, text=True)
    if check and result.returncode not in (0, 3):
        raise AssertionError(f"lipwalk {' '.join(args)}: exit {result.returncode}\n{result.stderr}")
    return result


def cli_error(*args):
    """The message of a failing command: stderr without the 'lipwalk: error: ' prefix."""
    result = run_cli(*args, check=False)
    assert result.returncode == 2, result.stderr
    first = result.stderr.splitlines()[0]
    prefix = "lipwalk: error: "
    assert first.startswith(prefix), first
    return first[len(prefix):]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def read_json(path):
    with open(path) as f:
        return json.load(f)


@pytest.fixture
def source_dir():
    return SOURCE_DIR
