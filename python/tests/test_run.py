"""wisp.run and wisp.read_run: the CLI's outputs and errors, Ctrl-C and
resume, a run folder read back as NumPy arrays."""

import hashlib
import os
import signal

import numpy as np
import pytest

import wisp
from conftest import run_cli, small_scene_dict
from ply import read_ply


def checksums(folder):
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            path = os.path.join(root, f)
            rel = os.path.relpath(path, folder)
            if rel == ".wisp-run" or rel == ".wisp-lock" or rel == "stats.jsonl":
                continue
            out[rel] = hashlib.sha256(open(path, "rb").read()).hexdigest()
    return out


def stats_without_wall_time(folder):
    import json
    lines = [json.loads(line) for line in open(os.path.join(folder, "stats.jsonl"))]
    for s in lines:
        s.pop("wall_seconds", None)
    return lines


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "small.json"
    path.write_text(wisp.Scene.from_dict(small_scene_dict(frames=3, preview_every=3)).to_json())
    return path


def test_run_writes_what_wisp_run_writes(tmp_path, scene_file):
    code, _, err = run_cli("run", str(scene_file), "--out", str(tmp_path / "cli"), "--quiet", "--threads", "1")
    assert code == 0, err
    seen = []
    summary = wisp.run(wisp.Scene.load(scene_file), tmp_path / "py", threads=1, progress=seen.append)
    assert summary["frames_written"] == 4 and summary["steps"] > 0
    assert [p["frame"] for p in seen] == [0, 1, 2, 3] and seen[-1]["frames"] == 3
    assert set(summary["profile"]) == set(wisp.stage_names)
    cli, py = checksums(tmp_path / "cli"), checksums(tmp_path / "py")
    assert "frames/frame_00003.ply" in py and "previews/frame_00003.png" in py
    assert cli == py
    assert stats_without_wall_time(tmp_path / "cli") == stats_without_wall_time(tmp_path / "py")


def test_frames_override_and_a_path_for_the_scene(tmp_path, scene_file):
    summary = wisp.run(str(scene_file), tmp_path / "out", frames=1, threads=1)
    assert summary["frames_written"] == 2
    assert sorted(os.listdir(tmp_path / "out" / "frames")) == ["frame_00000.ply", "frame_00001.ply"]


def test_a_folder_of_someone_elses_files_is_an_input_error(tmp_path, small_scene):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "thesis.tex").write_text("keep me")
    with pytest.raises(wisp.InputError) as e:
        wisp.run(small_scene, tmp_path / "mine", frames=1, threads=1)
    assert "thesis.tex" in str(e.value) and e.value.kind == "invalid_input"
    assert not isinstance(e.value, wisp.SceneError)
    assert os.listdir(tmp_path / "mine") == ["thesis.tex"]


def test_an_unwritable_folder_is_an_output_error(tmp_path, small_scene):
    (tmp_path / "file").write_text("")
    with pytest.raises(wisp.OutputError) as e:
        wisp.run(small_scene, tmp_path / "file" / "out", frames=1, threads=1)
    assert isinstance(e.value, OSError) and e.value.kind == "io"
    assert str(e.value).startswith(str(tmp_path / "file"))


def test_a_blow_up_is_a_diverged_error(tmp_path):
    d = small_scene_dict(frames=2)
    d["solver"]["time_step"] = {"fixed": 0.04}
    d["solver"]["stiffness"] = 1e6
    d["emitters"][0]["velocity"] = [0, 50, 0]
    scene = wisp.Scene.from_dict(d)
    with pytest.raises(wisp.DivergedError) as e:
        wisp.run(scene, tmp_path / "out", threads=1, force=True)
    assert e.value.kind == "diverged" and isinstance(e.value, RuntimeError)
    assert (tmp_path / "out" / "frames" / "frame_00000.ply").exists()


def test_ctrl_c_stops_with_a_checkpoint_and_resume_finishes_alike(tmp_path):
    scene = wisp.Scene.from_dict(small_scene_dict(frames=6))
    wisp.run(scene, tmp_path / "whole", threads=1)

    def interrupt(progress):
        if progress["frame"] == 2:
            signal.raise_signal(signal.SIGINT)  # as Ctrl-C does

    with pytest.raises(KeyboardInterrupt) as e:
        wisp.run(scene, tmp_path / "cut", threads=1, progress=interrupt)
    assert any("resume=True" in n for n in getattr(e.value, "__notes__", []))
    assert os.listdir(tmp_path / "cut" / "checkpoints")
    assert not (tmp_path / "cut" / "frames" / "frame_00006.ply").exists()
    summary = wisp.run(scene, tmp_path / "cut", threads=1, resume=True)
    assert summary["resumed_from"] == 2
    whole, cut = checksums(tmp_path / "whole"), checksums(tmp_path / "cut")
    assert {k: v for k, v in cut.items() if k.startswith("frames/")} == \
        {k: v for k, v in whole.items() if k.startswith("frames/")}


def test_read_run_of_a_cli_run(tmp_path, scene_file):
    code, _, err = run_cli("run", str(scene_file), "--out", str(tmp_path / "run"), "--quiet", "--threads", "1")
    assert code == 0, err
    run = wisp.read_run(tmp_path / "run")
    assert len(run.frames) == 4 and run.frames.numbers == [0, 1, 2, 3]
    assert run.frames.times == pytest.approx([0, 0.05, 0.1, 0.15])
    assert run.scene.to_json() == (tmp_path / "run" / "scene.resolved.json").read_text()
    assert run.scene.solver.particle_spacing == pytest.approx(0.04)
    last = run.frames[-1]
    assert last.number == 3 and last.count > 0
    file = read_ply(tmp_path / "run" / "frames" / "frame_00003.ply")
    assert set(file) <= set(last)
    for name, values in file.items():
        assert np.array_equal(last[name], values)
    assert last.units["temperature"] == "K"
    assert [s["frame"] for s in run.stats] == [0, 1, 2, 3]
    assert run.stats[3]["particles"] == last.count
    df = pytest.importorskip("pandas") and run.stats_frame()
    assert list(df["frame"]) == [0, 1, 2, 3] and "centroid_y" in df.columns
    with pytest.raises(IndexError):
        run.frames[4]


def test_read_run_of_a_folder_that_is_not_a_run(tmp_path):
    with pytest.raises(wisp.InputError, match="scene.resolved.json"):
        wisp.read_run(tmp_path)
