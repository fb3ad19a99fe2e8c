"""What the wisp module's tests share: the source tree, the wisp program,
and a small scene (a plume in a small box) that runs in a second or two."""

import os
import subprocess

import pytest

import wisp

SOURCE_DIR = os.path.abspath(os.environ.get("WISP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")))
WISP_CLI = os.path.abspath(os.environ.get("WISP_CLI", os.path.join(SOURCE_DIR, "build", "wisp")))


def small_scene_dict(**output):
    """A hot plume in a 0.6 m box at 4 cm spacing: a few hundred particles."""
    d = {
        "name": "small plume",
        "domain": {"min": [-0.3, 0, -0.3], "max": [0.3, 0.8, 0.3], "boundary": "open"},
        "solver": {"particle_spacing": 0.04, "time_step": {"max": 0.004}},
        "compositions": {"smoke": {"aerosol": {"loading": 0.005}}},
        "emitters": [{"composition": "smoke", "mode": "continuous",
                      "shape": {"type": "disc", "center": [0, 0.05, 0], "radius": 0.1, "normal": [0, 1, 0]},
                      "rate": 2000, "velocity": [0, 0.5, 0], "velocity_jitter": 0.05, "temperature": 500,
                      "seed": 3}],
        "output": {"fps": 20, "frames": 3, "preview_every": 0},
    }
    d["output"].update(output)
    return d


@pytest.fixture
def small_scene():
    return wisp.Scene.from_dict(small_scene_dict())


def run_cli(*args):
    """Runs the wisp program; returns (exit code, stdout, stderr)."""
    env = dict(os.environ, OMP_WAIT_POLICY="passive")  # its threads sleep at barriers on a shared machine
    p = subprocess.run([WISP_CLI, *args], capture_output=True, text=True, timeout=120, env=env)
    return p.returncode, p.stdout, p.stderr
