"""The examples in examples/ run (their --quick versions) and do what they say."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples")


def run_example(name, cwd, *args):
    result = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), "--quick", *args],
                            cwd=cwd, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


def test_walk_and_plot_writes_a_png(tmp_path):
    out = run_example("walk_and_plot.py", tmp_path, "--out", "v.png")
    with open(tmp_path / "v.png", "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert "wrote v.png" in out


def test_closed_loop_walks_toward_the_goal(tmp_path):
    out = run_example("closed_loop.py", tmp_path, "--goal", "2", "1")
    lines = [line for line in out.splitlines() if line.startswith("t ")]
    assert len(lines) >= 4  # one command per simulated second
    first_x = float(lines[0].split("(")[1].split(",")[0])
    last_x = float(lines[-1].split("(")[1].split(",")[0])
    assert last_x > first_x + 0.3  # it walked toward x = 2


@pytest.mark.skipif(os.cpu_count() is None, reason="needs a core count")
def test_tune_gain_sweeps_the_rates(tmp_path):
    out = run_example("tune_gain.py", tmp_path, "--workers", "2")
    assert "best: regulator.learning_rate=" in out
