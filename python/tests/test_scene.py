"""Scenes from Python: loading, the CLI's errors, keys read and set with
their ranges checked, the resolved scene."""

import json

import pytest

import wisp
from conftest import SOURCE_DIR, run_cli, small_scene_dict


def cli_error(path):
    """What `wisp validate` prints after "wisp: error: "."""
    code, _, err = run_cli("validate", str(path))
    assert code == 2
    line = err.strip().splitlines()[0]
    assert line.startswith("wisp: error: ")
    return line[len("wisp: error: "):]


def test_load_reads_every_default(tmp_path):
    s = wisp.Scene.load(f"{SOURCE_DIR}/scenes/default.json")
    assert s.name == "plume under a plate"
    assert s["solver"]["viscosity"] == pytest.approx(0.01)
    assert s.solver.turbulence.seed == 1
    # A key the file leaves out reads as its default.
    assert s.output.checkpoint_every == 0
    assert s.emitters[0].shape.type == "disc"
    assert s.ambient.gravity == pytest.approx([0, -9.81, 0])


def test_value_error_has_the_cli_message_and_pointer(tmp_path):
    d = small_scene_dict()
    d["solver"]["viscosity"] = -0.5
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d, indent=2))
    with pytest.raises(wisp.SceneError) as e:
        wisp.Scene.load(path)
    assert str(e.value) == cli_error(path)
    assert e.value.pointer == "/solver/viscosity"
    assert e.value.line is None
    assert "viscosity" in str(e.value)


def test_syntax_error_has_line_and_column(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{\n  "name": "x",\n  "solver": {"viscosity": 0.1,,}\n}\n')
    with pytest.raises(wisp.SceneError) as e:
        wisp.Scene.load(path)
    assert str(e.value) == cli_error(path)
    assert (e.value.line, e.value.column) == (3, 31)  # the second comma
    assert e.value.pointer is None


def test_unknown_key_in_a_dict_is_refused():
    d = small_scene_dict()
    d["solver"]["viscosty"] = 0.1
    with pytest.raises(wisp.SceneError) as e:
        wisp.Scene.from_dict(d)
    assert e.value.pointer == "/solver/viscosty"
    assert 'did you mean "viscosity"' in str(e.value)
    assert str(e.value).startswith("<dict>: /solver/viscosty: ")


def test_assignment_sets_by_key_and_attribute(small_scene):
    small_scene["solver"]["viscosity"] = 0.02
    assert small_scene.solver.viscosity == pytest.approx(0.02)
    small_scene.solver.turbulence.amplitude = 0.25
    assert small_scene.to_dict()["solver"]["turbulence"]["amplitude"] == pytest.approx(0.25)
    small_scene.emitters[0].temperature = 450
    assert small_scene["emitters"][0]["temperature"] == 450
    small_scene.ambient.wind = [0.1, 0, 0]
    assert small_scene.ambient.wind == pytest.approx([0.1, 0, 0])


@pytest.mark.parametrize("pointer, value, expected", [
    ("/solver/viscosity", -1, "/solver/viscosity: expected a number >= 0, got -1"),
    ("/solver/particle_spacing", 0, "/solver/particle_spacing"),
    ("/solver/neighbours", "fastest", "/solver/neighbours"),
    ("/output/fps", "thirty", "/output/fps"),
    ("/emitters/0/rate", -5, "/emitters/0/rate"),
])
def test_ranges_are_refused_on_assignment(small_scene, pointer, value, expected):
    before = small_scene.to_json()
    with pytest.raises(wisp.SceneError) as e:
        small_scene.set(pointer, value)
    assert e.value.pointer == pointer
    assert expected in str(e.value)
    assert small_scene.to_json() == before  # the scene keeps its old value


def test_attribute_assignment_is_checked(small_scene):
    with pytest.raises(ValueError, match="/solver/drag"):
        small_scene.solver.drag = float("-inf")
    with pytest.raises(wisp.SceneError, match="unknown key"):
        small_scene.solver.viscositee = 1.0


def test_to_dict_is_the_resolved_scene_a_run_writes(tmp_path):
    path = f"{SOURCE_DIR}/scenes/default.json"
    code, _, err = run_cli("run", path, "--out", str(tmp_path / "run"), "--frames", "0", "--quiet")
    assert code == 0, err
    written = (tmp_path / "run" / "scene.resolved.json").read_text()
    s = wisp.Scene.load(path)
    s.output.frames = 0
    assert s.to_json() == written
    assert s.to_dict() == json.loads(written)
    # It reads back to the same scene.
    assert wisp.Scene.from_dict(s.to_dict()).to_json() == written


def test_copy_is_independent(small_scene):
    other = small_scene.copy()
    other.solver.viscosity = 0.05
    assert small_scene.solver.viscosity != pytest.approx(0.05)
