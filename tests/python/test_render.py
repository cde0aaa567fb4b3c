import os
import json

import numpy as np
import pytest

import spp
from conftest import SOURCE, run_spp, sets

Image = pytest.importorskip("PIL.Image", reason="the CLI's PNG is decoded with Pillow (python3-pil)")


@pytest.mark.parametrize("t,size", [(1000.0, (160, 90)), (1234.5, (97, 64))])
def test_still_equals_the_cli_png(zigzag, tmp_path, t, size):
    png = tmp_path / "still.png"
    run_spp("render", zigzag, "--still", repr(t), "--size", f"{size[0]}x{size[1]}", "-o", str(png))
    expected = np.asarray(Image.open(png).convert("RGB"))
    got = spp.render_still(spp.load_scene(zigzag), t, size=size)
    assert got.dtype == np.uint8 and got.shape == (size[1], size[0], 3)
    assert np.array_equal(got, expected)


def test_still_of_another_time_differs(zigzag):
    a = spp.render_still(zigzag, 1000.0, size=(64, 36))
    b = spp.render_still(zigzag, 1003.0, size=(64, 36))
    assert not np.array_equal(a, b)


def test_render_writes_what_the_cli_writes(zigzag, tmp_path):
    short = {"time.duration": "0.4", "render.width": "64", "render.height": "36"}
    run_spp("render", zigzag, "-o", str(tmp_path / "cli"), *sets(short))
    scene = spp.load_scene(zigzag, **{"time.duration": 0.4, "render.width": 64,
                                      "render.height": 36})
    report = spp.render(scene, out_dir=tmp_path / "py")
    cli_frames = sorted(p.name for p in (tmp_path / "cli").glob("frame_*.png"))
    assert report["frames"] == len(cli_frames) > 1
    for name in cli_frames:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert (tmp_path / "py" / "scene.toml").read_text() == (tmp_path / "cli" / "scene.toml").read_text()
    assert json.loads((tmp_path / "py" / "run.json").read_text())["frames"] == report["frames"]


def test_render_refuses_another_scenes_folder(zigzag, tmp_path):
    scene = spp.load_scene(zigzag, **{"time.duration": 0.2, "render.width": 32,
                                      "render.height": 32})
    spp.render(scene, out_dir=tmp_path / "f")
    with pytest.raises(FileExistsError):
        spp.render(scene.replace(**{"model.g": 1.0}), out_dir=tmp_path / "f")
    with pytest.raises(ValueError):
        spp.render(scene)


def test_portrait_is_the_cli_figure(zigzag, tmp_path):
    run_spp("portrait", zigzag, "-o", str(tmp_path / "cli.png"), "--size", "320x240")
    spp.portrait(spp.load_scene(zigzag), tmp_path / "py.png", size=(320, 240))
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    # A physical size, as the command line takes it.
    run_spp("portrait", zigzag, "-o", str(tmp_path / "cli_cm.png"), "--width", "8.6cm",
            "--dpi", "100")
    spp.portrait(zigzag, tmp_path / "py_cm.png", size=("8.6cm", None), dpi=100)
    assert (tmp_path / "py_cm.png").read_bytes() == (tmp_path / "cli_cm.png").read_bytes()
    with pytest.raises(spp.InputError, match="a length with its unit"):
        spp.portrait(zigzag, tmp_path / "bad.png", size=("8.6furlong", None))
    with pytest.raises(spp.InputError, match="PNG, PDF, SVG or EPS"):
        spp.portrait(zigzag, tmp_path / "figure.jpg")


def test_figure_is_the_cli_figure(tmp_path):
    figure = os.path.join(SOURCE, "scenes", "figures", "fig4.toml")
    run_spp("figure", figure, "-o", str(tmp_path / "cli.png"), "--dpi", "100")
    spp.figure(figure, tmp_path / "py.png", dpi=100)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
