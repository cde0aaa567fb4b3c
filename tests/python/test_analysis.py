import json

import pytest

import spp
from conftest import run_spp, scene_path, sets


def test_classify_is_the_cli_json(zigzag):
    cli = json.loads(run_spp("classify", zigzag).stdout)
    assert spp.classify(spp.load_scene(zigzag)) == cli
    assert cli["motion"] == "zigzag-1"


def test_classify_takes_a_path_and_overrides_change_the_answer(zigzag):
    straight = {"model.g": 0.3}
    cli = json.loads(run_spp("classify", zigzag, *sets(straight)).stdout)
    assert spp.classify(spp.load_scene(zigzag, **straight)) == cli
    assert spp.classify(zigzag) == json.loads(run_spp("classify", zigzag).stdout)


def test_basins_is_the_cli_list():
    path = scene_path("gravity/coexistence.toml")
    cli = json.loads(run_spp("basins", path, "--samples", "6", "--seed", "3",
                             "--set", "time.transient=300.0").stdout)
    got = spp.basins(spp.load_scene(path, **{"time.transient": 300.0}), samples=6, seed=3)
    assert got == cli
    assert sum(a["count"] for a in got) == 6


def test_basins_checks_samples():
    with pytest.raises(spp.InputError, match="samples: error: must be from 1"):
        spp.basins(spp.Scene(model={"gamma": 3.0, "kappa": 0.2}), samples=0)


def test_continue_branch_is_the_cli_continuation(tmp_path):
    path = scene_path("gravity/straight_falling.toml")
    table, points = tmp_path / "cli.csv", tmp_path / "cli.json"
    cli = run_spp("continue", path, "--param", "model.g", "--to", "0.9", "--table", str(table),
                  "--points", str(points))
    got = spp.continue_branch(spp.load_scene(path), "model.g", 0.9,
                              table=tmp_path / "py.csv", points=tmp_path / "py.json")
    assert got["special"] == cli.stdout.splitlines()
    assert (tmp_path / "py.csv").read_text() == table.read_text()
    assert got["points"] == json.loads(points.read_text())
    assert len(got["table"]) == len(table.read_text().splitlines()) - 1


def test_continue_scan_is_the_cli_scan_continuation(tmp_path):
    # Fig 4's three orbits at gamma = 3, kappa = 0.2, over 0.95 <= g <= 1.05.
    path = scene_path("paper/fig4_frequency_gravity.toml")
    near = ["--set", "sweep.x.from=0.95", "--set", "sweep.x.to=1.05"]
    table, points = tmp_path / "cli.csv", tmp_path / "cli.json"
    cli = run_spp("continue", path, *near, "--table", str(table), "--points", str(points))
    got = spp.continue_scan(path, table=tmp_path / "py.csv", points=tmp_path / "py.json",
                            **{"sweep.x.from": 0.95, "sweep.x.to": 1.05})
    assert got["special"] == cli.stdout.splitlines()
    assert (tmp_path / "py.csv").read_text() == table.read_text()
    assert got["points"] == json.loads(points.read_text())
    assert sorted(set(got["table"]["branch"].tolist())) == [0, 1, 2]
    assert set(got["table"]["motion"].tolist()) >= {"circular-drift", "zigzag-1", "zigzag-2"}


def test_continue_scan_names_a_mistyped_key():
    with pytest.raises(spp.InputError, match="did you mean"):
        spp.continue_scan(scene_path("paper/fig4_frequency_gravity.toml"), **{"sweep.strat": 1.0})


def test_continue_branch_names_a_mistyped_parameter():
    with pytest.raises(spp.InputError, match='param: error: expected one of .*did you mean "model.kappa"'):
        spp.continue_branch(spp.load_scene(scene_path("gravity/straight_falling.toml")),
                            "model.kapa", 1.0)
