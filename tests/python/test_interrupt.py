"""Ctrl-C during a run: KeyboardInterrupt within a fraction of a second, and
no half-written file. Each run is a child process sent SIGINT, as a terminal
sends it."""
import os
import signal
import subprocess
import sys
import textwrap
import time

from conftest import scene_path

CHILD = textwrap.dedent("""
    import sys, time
    import spp
    scene = spp.load_scene(sys.argv[1], **{"time.transient": 1e6, "time.duration": 1.0,
                                          "render.width": 64, "render.height": 36})
    print("started", flush=True)
    try:
        if sys.argv[2] == "simulate":
            spp.simulate(scene)
        else:
            spp.render(scene, out_dir=sys.argv[3])
    except KeyboardInterrupt as e:
        print("KeyboardInterrupt", e, flush=True)
        sys.exit(7)
    print("finished", flush=True)
""")


def interrupt(job, *args):
    env = dict(os.environ)
    child = subprocess.Popen([sys.executable, "-c", CHILD, scene_path("gravity/zigzag1.toml"),
                              job, *args], stdout=subprocess.PIPE, text=True, env=env)
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.5)  # well into the run, which takes minutes
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=10)
    return child.returncode, out, time.monotonic() - sent


def test_ctrl_c_stops_a_simulation_quickly():
    code, out, seconds = interrupt("simulate")
    assert code == 7, out
    assert "KeyboardInterrupt" in out
    assert seconds < 0.5, f"{seconds:.2f} s from SIGINT to exit"


def test_ctrl_c_during_a_render_leaves_no_half_written_file(tmp_path):
    folder = tmp_path / "frames"
    code, out, seconds = interrupt("render", str(folder))
    assert code == 7, out
    assert seconds < 1.0, f"{seconds:.2f} s from SIGINT to exit"
    left = sorted(p.name for p in folder.iterdir()) if folder.exists() else []
    assert not [n for n in left if ".part" in n or n == "run.json"], left
