import threading
import time

import numpy as np

import spp
from conftest import SOURCE, run_spp

SCAN = f"{SOURCE}/tests/fixtures/sweeps/scan.toml"
GRID = f"{SOURCE}/tests/fixtures/sweeps/small.toml"


def cli_table(path, tmp_path, name):
    table = tmp_path / f"{name}.csv"
    run_spp("diagram", path, "-o", str(tmp_path / f"{name}.png"), "--table", str(table))
    return table.read_text()


def test_a_scan_is_the_diagram_table(tmp_path):
    expected = cli_table(SCAN, tmp_path, "cli")
    got = spp.sweep(SCAN, table=tmp_path / "py.csv")
    assert (tmp_path / "py.csv").read_text() == expected
    assert got.columns[:4] == ("x", "y", "init", "motion") and "branch" in got.columns
    assert got.x.dtype == np.float64 and got.init.dtype == np.int64
    assert np.isnan(got.y).all()  # a scan has no y
    assert len(got) == len(expected.splitlines()) - 1


def test_a_grid_given_as_a_dict_is_the_file(tmp_path):
    expected = cli_table(GRID, tmp_path, "cli")
    import tomllib

    with open(GRID, "rb") as f:
        as_dict = tomllib.load(f)
    # A dict has no folder of its own: its base is given from here.
    as_dict["base"] = f"{SOURCE}/tests/fixtures/sweeps/" + as_dict["base"]
    got = spp.sweep(as_dict, table=tmp_path / "py.csv")
    assert (tmp_path / "py.csv").read_text() == expected
    assert set(got.motion) <= {"motionless", "straight", "circular", "circular-drift",
                               "zigzag-1", "zigzag-2", "unclassified", "failed"}


def test_two_threads_run_two_sweeps_at_once():
    alone = spp.sweep(SCAN, threads=1)
    results, errors = [None, None], []

    def work(i):
        try:
            results[i] = spp.sweep(SCAN, threads=1)
        except Exception as e:  # reported below, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    ticks = 0
    for t in threads:
        t.start()
    # The GIL is released during the runs: this thread keeps running meanwhile.
    while any(t.is_alive() for t in threads):
        ticks += 1
        time.sleep(0.005)
    for t in threads:
        t.join()
    assert not errors, errors
    for r in results:
        assert r.columns == alone.columns
        for c in r.columns:
            assert np.array_equal(r[c], alone[c], equal_nan=r[c].dtype.kind == "f"), c
    assert ticks > 10


def test_a_bad_sweep_key_is_a_value_error():
    bad = f"{SOURCE}/tests/fixtures/sweeps/bad_key.toml"
    cli = run_spp("diagram", bad, "-o", "/tmp/never.png", check=False)
    try:
        spp.sweep(bad)
    except spp.InputError as e:
        assert str(e) == cli.stderr.strip()
    else:
        raise AssertionError("no InputError")


def test_to_pandas_has_the_same_columns():
    pandas = __import__("pytest").importorskip("pandas", reason="pandas is not installed (python3-pandas)")
    table = spp.sweep(SCAN)
    frame = table.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert tuple(frame.columns) == table.columns and len(frame) == len(table)
