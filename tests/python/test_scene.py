"""Scenes from Python: overrides as the command line takes them, and SceneError with the
command line's file:line:column text."""

import pytest

import flock2
from conftest import QUICK, cli


def test_a_scene_loads_with_overrides_from_a_dict_and_a_seed():
    scene = flock2.load_scene(QUICK, set={"flock.0.count": 300, "world.wind": [1.5, 0, 0],
                                          "social.targets": "literal", "world.wrap": False},
                              seed=9)
    assert scene.bird_count == 300
    assert scene.seed == 9
    assert scene["world.wind"] == [1.5, 0.0, 0.0]
    assert scene["social.targets"] == "literal"
    assert scene["world.wrap"] is False
    assert scene.overrides == ["flock.0.count=300", "world.wind=[1.5, 0, 0]",
                               'social.targets="literal"', "world.wrap=false",
                               "simulation.seed=9"]
    assert scene.steps == round(scene.duration / scene.dt)
    assert "[simulation]" in scene.resolved


def test_overrides_may_be_the_strings_of_set():
    scene = flock2.load_scene(QUICK, set=["flock.0.count=42", "simulation.duration=2"])
    assert scene.bird_count == 42
    assert scene.duration == 2.0


def test_a_bad_override_raises_scene_error_with_the_command_lines_text():
    with pytest.raises(flock2.SceneError) as e:
        flock2.load_scene(QUICK, set={"social.fov": 400})
    done = cli("run", QUICK, "--set", "social.fov=400", check=False)
    assert done.returncode == 2
    printed = [line[len("error: "):] for line in done.stderr.splitlines()
               if line.startswith("error: ")]
    assert str(e.value).splitlines() == printed
    assert e.value.messages == printed
    assert "[social] fov: expected a number in [0.0, 360.0] degrees, got 400" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_a_bad_file_raises_scene_error_with_the_location(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[simulation]\nduration = 5.0\n\n[social]\nfov = 400.0\nboundry = 1\n")
    with pytest.raises(flock2.SceneError) as e:
        flock2.load_scene(bad)
    text = str(e.value)
    assert f"{bad}:5:7: [social] fov" in text
    assert f"{bad}:6:1: [social] boundry" in text  # and the misspelt key, with its suggestion
    assert "boundary" in text
    done = cli("run", bad, check=False)
    printed = [line[len("error: "):] for line in done.stderr.splitlines()
               if line.startswith("error: ")]
    assert text.splitlines() == printed


def test_a_seed_must_be_a_whole_number():
    with pytest.raises(ValueError):
        flock2.load_scene(QUICK, seed=-1)
    with pytest.raises(ValueError):
        flock2.load_scene(QUICK, seed=1.5)
