import numpy as np
import pytest

import spp
from conftest import csv_columns, run_spp, scene_path, sets

SHORT = {"time.transient": "50.0", "time.duration": "20.0"}


@pytest.mark.parametrize("name", ["gravity/zigzag1.toml", "electric/zigzag2.toml",
                                  "free/circular.toml", "paper/fig10c_reduced_g0245132.toml"])
def test_arrays_equal_the_csv_bit_for_bit(name):
    path = scene_path(name)
    cli = csv_columns(run_spp("simulate", path, "--every", "0.05", *sets(SHORT)).stdout)
    scene = spp.load_scene(path, **{"time.transient": 50.0, "time.duration": 20.0})
    traj = spp.simulate(scene, every=0.05)
    assert traj.columns == spp.COLUMNS == tuple(cli)
    for column in spp.COLUMNS:
        a = traj[column]
        assert a.dtype == np.float64 and a.shape == cli[column].shape, column
        # The same doubles: equal as bits, not within a tolerance.
        assert np.array_equal(a.view(np.uint64), cli[column].view(np.uint64)), column


def test_arrays_are_views_of_the_run_not_copies(zigzag):
    traj = spp.simulate(spp.load_scene(zigzag, **{"time.duration": 5.0}), every=0.1)
    for column in spp.COLUMNS:
        a = traj[column]
        assert not a.flags.owndata and a.base is not None, column
    assert traj.t[0] == pytest.approx(spp.load_scene(zigzag).to_dict()["time"]["transient"])


def test_every_is_checked():
    with pytest.raises(spp.InputError, match="every: error: must be a finite number > 0"):
        spp.simulate(spp.Scene(model={"gamma": 3.0, "kappa": 0.2}), every=0.0)


def test_progress_is_called_with_the_time_reached(zigzag):
    seen = []
    spp.simulate(spp.load_scene(zigzag, **{"time.transient": 2000.0, "time.duration": 1.0}),
                 progress=lambda done, total: seen.append((done, total)))
    assert seen, "no progress reported over a run of a second or more"
    assert all(total == 2001.0 for _, total in seen)
    assert seen[-1][0] > seen[0][0] or len(seen) == 1


def test_a_blow_up_raises_numerical_failure_with_time_and_state():
    scene = spp.load_scene(scene_path("free/circular.toml"),
                           **{"integrator.method": "rk4", "integrator.dt": 1.5})
    cli = run_spp("simulate", scene_path("free/circular.toml"), "--set",
                  "integrator.method=\"rk4\"", "--set", "integrator.dt=1.5", check=False)
    assert cli.returncode == 3
    with pytest.raises(spp.NumericalFailure) as failure:
        spp.simulate(scene)
    assert str(failure.value) in cli.stderr  # spp's own message, its prefix aside
    assert failure.value.time > 0
    assert set(failure.value.state) == {"x", "y", "v1", "v2", "S11", "S12"}


def test_an_exception_in_progress_stops_the_run_and_is_raised(zigzag):
    class Enough(Exception):
        pass

    def progress(done, total):
        raise Enough(done)

    # A run of minutes without the stop: raised within the first slices.
    scene = spp.load_scene(zigzag, **{"time.transient": 1e6, "time.duration": 1.0})
    with pytest.raises(Enough):
        spp.simulate(scene, progress=progress)
    # The stop was for that run only: the next one runs whole.
    assert len(spp.simulate(spp.load_scene(zigzag, **{"time.duration": 1.0}))) == 101
