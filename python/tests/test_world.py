"""A World stepped from Python: zero-copy arrays, the same frames as
`wisp run`, profile and warnings, Ctrl-C, a parameter changed mid-run."""

import signal

import numpy as np
import pytest

import wisp
from conftest import run_cli, small_scene_dict
from ply import read_ply


def test_arrays_view_the_engine_memory_and_see_a_step(small_scene):
    w = wisp.World(small_scene, threads=1)
    w.advance_to(0.1)
    p = w.particles
    n = p.count
    assert n > 0 and list(p)[:3] == ["x", "y", "z"]
    y = p["y"]
    assert y.dtype == np.float32 and y.shape == (n,)
    assert not y.flags.writeable and not y.flags.owndata
    # Two views of one attribute share memory: no copy was made.
    assert np.shares_memory(y, p["y"])
    kept = p.copy()
    assert kept["y"].flags.owndata
    ids = p["id"]
    before = {int(i): float(v) for i, v in zip(ids, y)}
    w.step(w.stable_dt())
    # The same particles (by id) moved, and an array taken before the step
    # of the same length sees the new values in place.
    now = w.particles
    if now.count == n:
        assert np.shares_memory(y, now["y"])
    after = {int(i): float(v) for i, v in zip(now["id"], now["y"])}
    moved = [k for k in before if k in after and after[k] != before[k]]
    assert len(moved) > n // 2
    assert kept["y"].tolist() == [before[int(i)] for i in kept["id"]]


def test_world_matches_the_frames_of_wisp_run(tmp_path):
    scene = wisp.Scene.from_dict(small_scene_dict(frames=3))
    path = tmp_path / "small.json"
    path.write_text(scene.to_json())
    code, _, err = run_cli("run", str(path), "--out", str(tmp_path / "run"), "--quiet", "--threads", "2")
    assert code == 0, err
    w = wisp.World(scene, threads=1)  # the thread count changes nothing
    fps = scene.output.fps
    for k in range(4):
        w.advance_to(k / fps)
        frame = read_ply(tmp_path / "run" / "frames" / f"frame_{k:05d}.ply")
        assert w.particles.count == len(frame["x"])
        assert list(frame) == w.particles.exported
        for name, values in frame.items():
            mine = w.particles[name]
            assert mine.dtype == values.dtype
            assert mine.tobytes() == values.tobytes(), f"frame {k}: {name} differs"
    assert w.particles.count > 100


def test_profile_step_count_and_time(small_scene):
    w = wisp.World(small_scene, threads=1)
    assert w.time == 0 and w.step_count == 0
    dt = w.stable_dt()
    assert 0 < dt <= 0.004 * (1 + 1e-6)  # solver.time_step.max, as a float
    w.step(dt / 2)
    assert w.time == pytest.approx(dt / 2) and w.step_count == 1
    w.advance_to(0.05)
    assert w.time == 0.05
    assert set(w.profile) == set(wisp.stage_names)
    assert w.profile["grid"] > 0 and w.profile["density"] > 0
    w.reset_profile()
    assert sum(w.profile.values()) == 0
    with pytest.raises(ValueError, match="dt"):
        w.step(0)


def test_reaching_max_particles_is_a_warning():
    d = small_scene_dict()
    d["solver"]["max_particles"] = 50
    w = wisp.World(wisp.Scene.from_dict(d), threads=1)
    w.advance_to(0.1)
    assert w.particles.count <= 50
    assert len(w.warnings) == 1 and "max_particles" in w.warnings[0]


def test_a_signal_stops_advance_to_after_a_step(small_scene):
    class Stop(Exception):
        pass

    def on_alarm(signum, frame):
        raise Stop()

    old = signal.signal(signal.SIGALRM, on_alarm)
    try:
        w = wisp.World(small_scene, threads=1)
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        with pytest.raises(Stop):
            w.advance_to(30.0)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert 0 < w.time < 30.0
    t = w.time
    w.advance_to(t + 0.02)  # the world goes on
    assert w.time == pytest.approx(t + 0.02)


def test_set_scene_changes_a_parameter_mid_run(small_scene):
    w = wisp.World(small_scene, threads=1)
    w.advance_to(0.1)
    ids = w.particles["id"].copy()
    hotter = small_scene.copy()
    hotter.emitters[0].temperature = 800
    w.set_scene(hotter)
    assert w.time == 0.1 and np.array_equal(w.particles["id"], ids)
    w.advance_to(0.2)
    new = w.particles["id"] > ids.max()
    assert new.any() and w.particles["temperature"][new].max() > 600
    fewer = small_scene_dict()
    fewer["emitters"] = []
    with pytest.raises(wisp.InputError, match="emitters"):
        w.set_scene(wisp.Scene.from_dict(fewer))
