import os
import subprocess
import sys

import pytest

import spp
from conftest import run_spp, scene_path


def test_overrides_change_the_scene_as_set_does(zigzag):
    scene = spp.load_scene(zigzag, **{"model.g": 1.1})
    assert scene.to_dict()["model"]["g"] == 1.1
    assert scene.path == zigzag and scene.overrides == [("model.g", "1.1")]
    cli = spp.load_scene(zigzag).replace(**{"model.g": 1.1})
    assert cli.to_toml() == scene.to_toml()


def test_replace_gives_a_new_scene_and_leaves_the_old(zigzag):
    a = spp.load_scene(zigzag)
    b = a.replace(**{"time.duration": 12.5, "initial.v": [0.25, -0.5]})
    assert a.to_dict()["time"]["duration"] != 12.5
    assert b.to_dict()["time"]["duration"] == 12.5
    assert b.to_dict()["initial"]["v"] == [0.25, -0.5]


def test_a_scene_built_in_python_equals_the_file(zigzag, tmp_path):
    file = spp.load_scene(zigzag)
    d = file.to_dict()
    built = spp.Scene(title=d["title"], model=d["model"], initial=d["initial"],
                      integrator=d["integrator"], time=d["time"], render=d["render"],
                      portrait=d["portrait"], basins=d["basins"])
    assert built.path is None
    assert built.to_dict() == d
    # to_toml is a scene file that reads back to the same scene.
    written = tmp_path / "scene.toml"
    written.write_text(built.to_toml())
    assert spp.load_scene(written).to_dict() == d


def test_to_toml_is_what_a_render_folder_records(zigzag, tmp_path):
    out = tmp_path / "frames"
    run_spp("render", zigzag, "-o", str(out), "--size", "64x36", "--set", "time.duration=0.5")
    scene = spp.load_scene(zigzag, **{"render.width": 64, "render.height": 36,
                                      "time.duration": 0.5})
    # The folder's copy opens with a comment on what it is; the rest is the same text.
    recorded = (out / "scene.toml").read_text()
    assert recorded.startswith("#") and recorded.endswith(scene.to_toml())


def test_an_unknown_key_is_a_value_error_naming_file_line_column_and_key(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[model]\ngamma = 3.0\nkapa = 0.2\n")
    cli = run_spp("simulate", str(bad), check=False)
    assert cli.returncode == 2
    with pytest.raises(ValueError) as error:
        spp.load_scene(bad)
    assert isinstance(error.value, spp.InputError)
    assert str(error.value) == cli.stderr.strip()
    assert str(error.value).startswith(f"{bad}:3:1: error: ")
    assert error.value.line == 3 and error.value.column == 1
    assert "model.kapa" in error.value.key


def test_a_bad_override_names_it(zigzag):
    with pytest.raises(spp.InputError) as error:
        spp.load_scene(zigzag, **{"model.kappa": 0})
    cli = run_spp("simulate", zigzag, "--set", "model.kappa=0", check=False)
    assert str(error.value) == cli.stderr.strip()
    assert error.value.key == "model.kappa"


def test_a_bad_value_in_a_built_scene_names_its_key():
    with pytest.raises(spp.InputError, match="model.kappa"):
        spp.Scene(model={"gamma": 3.0, "kappa": 0.0})
    with pytest.raises(spp.InputError, match="model.nonsense"):
        spp.Scene(model={"gamma": 3.0, "kappa": 0.2, "nonsense": 1.0})
    with pytest.raises(TypeError):
        spp.Scene(model=3.0)


def test_a_missing_file_is_a_value_error():
    with pytest.raises(spp.InputError, match="/nonexistent.toml"):
        spp.load_scene("/nonexistent.toml")


def test_help_shows_docstrings():
    for f in (spp.load_scene, spp.simulate, spp.classify, spp.basins, spp.sweep,
              spp.continue_branch, spp.continue_scan, spp.render_still, spp.render, spp.portrait, spp.Scene):
        assert f.__doc__ and len(f.__doc__) > 40, f.__name__


def test_an_interpreter_without_numpy_is_told_which_one_spp_was_built_for():
    # -S leaves dist-packages (and so Debian's numpy) off the path, as a
    # pyenv or venv python3 first on PATH would.
    package = os.path.dirname(os.path.dirname(spp.__file__))
    code = f"import sys; sys.path.insert(0, {package!r}); import spp"
    done = subprocess.run([sys.executable, "-S", "-c", code], capture_output=True, text=True)
    assert done.returncode != 0
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: spp needs numpy, which ")
    assert "spp was built for " + spp._core.built_for in last
    assert "-DPython_EXECUTABLE=" in last
