"""The examples in examples/python/, each run small (--quick) and headless:
they finish, and the PNG they write is a picture."""

import os
import subprocess
import sys

import pytest

import wisp
from conftest import SOURCE_DIR

EXAMPLES = ["plume_height_sweep.py", "temperature_profile.py", "wind_change.py"]


@pytest.mark.parametrize("example", EXAMPLES)
def test_example_runs_and_draws(tmp_path, example):
    out = tmp_path / "plot.png"
    package = os.path.dirname(os.path.dirname(os.path.abspath(wisp.__file__)))  # the wisp these tests import
    env = dict(os.environ, MPLBACKEND="Agg", OMP_WAIT_POLICY="passive", PYTHONPATH=package)
    p = subprocess.run([sys.executable, "-W", "error::UserWarning", os.path.join(SOURCE_DIR, "examples", "python", example),
                        "--quick", "--threads", "1", "--out", str(out)],
                       capture_output=True, text=True, timeout=60, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
