#!/usr/bin/python3
"""spp's performance figures in one run, each beside its anchor (issue 11):

  /usr/bin/python3 bench/bench_all.py [--build build] [--memory]
  cmake --build build --target bench            (the same, with --build set)

Every figure is a command a user types, timed from outside: wall time and the
CPU time (user + sys) of the process and its children (ffmpeg included), and
with --memory the peak resident memory of the Fig 1(a) sweep and of a
10,000-frame render. The anchors: the plain scalar C loop for one RK4 step
(spp_bench, same translation unit), and scipy + matplotlib (anchor_scipy.py)
drawing the same picture and integrating one sweep point. The load average is
printed first: the machine is shared, and figures taken above ~0.5 are not
worth quoting. Nothing here asserts a time.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "scenes/gravity/zigzag1.toml")
SWEEP = os.path.join(ROOT, "scenes/paper/fig1a_gravity_kappa02.toml")
REFERENCE = os.path.join(ROOT, "tests/fixtures/sweeps/fig1a_reference_rk4.csv")
PYTHON = "/usr/bin/python3"  # Debian's, where python3-scipy and python3-matplotlib are


def timed(command):
    """Runs a command; (wall s, CPU s of it and its children, peak RSS kB, stdout, stderr)."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=out, stderr=err)
        # wait4, not wait: the resources of this command alone, ffmpeg included.
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        text, errors = out.read().decode(), err.read().decode()
    if process.returncode != 0:
        sys.exit(f"bench: {' '.join(command)} failed ({process.returncode}): {errors}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss, text, errors


def frames_of(directory):
    with open(os.path.join(directory, "run.json")) as f:
        return json.load(f)["frames"]


def classes(path):
    with open(path) as f:
        return {(r["x"], r["y"], r["init"]): (r["motion"], r["period"]) for r in csv.DictReader(f)}


# The README's performance table, printed by --markdown from the figures above it.
ROWS = []


def row(figure, command, measured, anchor=""):
    ROWS.append(f"| {figure} | `{command}` | {measured} | {anchor} |")


def line(name, wall, cpu, extra=""):
    print(f"  {name:<44} {wall:8.2f} s wall {cpu:8.2f} s CPU  {extra}")


def mpi_lines(build, spp, table, work):
    """The same sweep under mpirun -n 2, when build/ is the MPI build (docs/mpi.md)."""
    mpirun = shutil.which("mpirun")
    if not mpirun or not os.path.exists(os.path.join(build, "spp_bench_mpi")):
        print("  (not the MPI build: cmake -DSPP_MPI=ON adds mpirun -n 2 here)")
        return
    # mpirun refuses root unless told twice; it binds each of 2 ranks to a core.
    os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    shared = os.path.join(work, "fig1a_mpi.csv")
    wall, cpu, _, _, _ = timed([mpirun, "-n", "2", "--oversubscribe", spp, "diagram", SWEEP,
                                "-o", os.path.join(work, "d_mpi.png"), "--table", shared,
                                "--threads", "1", "--quiet"])
    with open(table, "rb") as a, open(shared, "rb") as b:
        same = "the same table byte for byte" if a.read() == b.read() else "A DIFFERENT TABLE"
    line("mpirun -n 2, 1 thread each", wall, cpu, same)
    row("Fig 1(a) sweep under MPI, 2 ranks of 1 thread", "mpirun -n 2 spp diagram ... --threads 1",
        f"{wall:.1f} s wall, {same}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--memory", action="store_true",
                        help="also the peak memory of a 10,000-frame render (a minute more)")
    parser.add_argument("--markdown", action="store_true",
                        help="end with the figures as the rows of README's performance table")
    args = parser.parse_args()
    spp = os.path.join(args.build, "spp")
    work = tempfile.mkdtemp(prefix="spp-bench-")
    try:
        load = os.getloadavg()
        print(f"spp bench, {time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} cores, "
              f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")

        # The step against the plain C loop (Google Benchmark, CPU time).
        _, _, _, out, _ = timed([os.path.join(args.build, "spp_bench"),
                                 "--benchmark_filter=Rk4Step|PlainLoopStep|Run1e7",
                                 "--benchmark_format=json"])
        bench = {b["name"]: b for b in json.loads(out)["benchmarks"]}
        step, plain = bench["BM_Rk4Step"]["cpu_time"], bench["BM_PlainLoopStep"]["cpu_time"]
        run, plain_run = (bench["BM_Rk4Run1e7/iterations:3"]["cpu_time"],
                          bench["BM_PlainLoopRun1e7/iterations:3"]["cpu_time"])
        print("RK4 step of the full model (CPU time)")
        print(f"  spp {step:.1f} ns, plain C loop {plain:.1f} ns: {step / plain:.2f} x")
        print(f"  10^7 steps sampled every 0.01: spp {run:.0f} ms, plain loop {plain_run:.0f} ms: "
              f"{run / plain_run:.2f} x")
        row("RK4 step of the full model (CPU)", "spp_bench", f"{step:.1f} ns",
            f"plain C loop {plain:.1f} ns ({step / plain:.2f} x)")

        # The sweep, and its classes against the reference with every shortcut off.
        print("Fig 1(a) sweep, 2,852 runs (spp diagram, both cores)")
        table = os.path.join(work, "fig1a.csv")
        wall, cpu, rss, _, _ = timed([spp, "diagram", SWEEP, "-o", os.path.join(work, "d.png"),
                                      "--table", table, "--quiet"])
        ours, ref = classes(table), classes(REFERENCE)
        same = sum(ours[k][0] == ref[k][0] for k in ref)
        worst = max((abs(float(ours[k][1]) / float(ref[k][1]) - 1) for k in ref
                     if ours[k][0] == ref[k][0] and ref[k][1] and ours[k][1]), default=0.0)
        line("classified and drawn", wall, cpu, f"{rss / 1024:.0f} MB peak")
        print(f"  the same class as the reference (RK4, dt = 1e-4, whole transients) at "
              f"{same} of {len(ref)} runs; periods within {worst:.1e} of it")
        row("Fig 1(a) sweep: 2,852 runs classified, lines computed, figure drawn",
            "spp diagram scenes/paper/fig1a_gravity_kappa02.toml",
            f"{wall:.2f} s wall ({cpu:.1f} s CPU), {rss / 1024:.0f} MB peak",
            f"the reference's class (RK4, dt = 1e-4, whole transients) at {same} of {len(ref)} "
            f"runs, periods within {worst:.0e}")
        mpi_lines(args.build, spp, table, work)
        _, _, _, out, _ = timed([PYTHON, os.path.join(ROOT, "bench/anchor_scipy.py"), "point"])
        point = json.loads(out)
        wall, cpu, _, _, _ = timed([spp, "classify", SCENE, "--set", "time.transient=1500.0",
                                    "--set", "time.duration=500.0"])
        print(f"  one point over its whole transient: spp classify {wall:.3f} s, scipy "
              f"solve_ivp + sampling {point['seconds']:.2f} s: {point['seconds'] / wall:.0f} x")
        row("one sweep point, 2,000 time units", "spp classify ... time.transient=1500",
            f"{wall:.3f} s", f"scipy solve_ivp {point['seconds']:.2f} s "
            f"({point['seconds'] / wall:.0f} x slower)")

        # Rendering: PNG frames, video, both; then the scipy + matplotlib anchor.
        print("spp render scenes/gravity/zigzag1.toml, 1280x720")
        frames = os.path.join(work, "frames")
        video = os.path.join(work, "v.mp4")
        runs = {
            "PNG frames": [spp, "render", SCENE, "-o", frames, "--force", "--quiet"],
            "--video v.mp4 --no-frames": [spp, "render", SCENE, "--video", video, "--no-frames",
                                          "--quiet"],
            "PNG frames and --video v.mp4": [spp, "render", SCENE, "-o", frames, "--force",
                                             "--video", video, "--quiet"],
        }
        rates, count, measured = {}, 0, {}
        for name, command in runs.items():
            wall, cpu, rss, _, _ = timed(command)
            count = count or frames_of(frames)  # the first run writes run.json
            rates[name] = count / wall
            size = f", {os.path.getsize(video) / 1e6:.2f} MB" if "video" in name else ""
            line(name, wall, cpu, f"{count / wall:6.1f} frames/s, {rss / 1024:.0f} MB peak{size}")
            measured[name] = (f"{count / wall:.0f} frames/s ({count} frames in {wall:.2f} s, "
                              f"{cpu:.1f} s CPU){size}")
        both, alone = rates["PNG frames and --video v.mp4"], min(
            rates["PNG frames"], rates["--video v.mp4 --no-frames"])
        print(f"  both together at {both / alone:.2f} of the slower alone")
        n = 60
        _, _, _, out, _ = timed([PYTHON, os.path.join(ROOT, "bench/anchor_scipy.py"), "render",
                                 str(n), os.path.join(work, "py")])
        py = json.loads(out)
        print(f"  scipy + matplotlib, the same picture: {py['frames_per_s']:.1f} frames/s "
              f"({n} frames); spp's PNG frames {rates['PNG frames'] / py['frames_per_s']:.0f} x "
              "faster")
        anchor = f"scipy + matplotlib {py['frames_per_s']:.1f} frames/s ({rates['PNG frames'] / py['frames_per_s']:.0f} x slower)"
        row("PNG frames, 1280x720", "spp render scenes/gravity/zigzag1.toml", measured["PNG frames"],
            anchor)
        row("video only (H.264, yuv420p)", "spp render ... --video v.mp4 --no-frames",
            measured["--video v.mp4 --no-frames"])
        row("PNG frames and video", "spp render ... --video v.mp4",
            measured["PNG frames and --video v.mp4"], f"{both / alone:.2f} of the slower alone")

        if args.memory:
            print("Peak memory of 10,001 frames (zigzag-1, time.duration = 1333.33)")
            long = ["--set", "time.duration=1333.3333333333333"]
            for name, command in {
                "--video --no-frames": [spp, "render", SCENE, "--video", video, "--no-frames",
                                        "--quiet"] + long,
                "PNG frames": [spp, "render", SCENE, "-o", frames, "--force", "--quiet"] + long,
            }.items():
                wall, cpu, rss, _, _ = timed(command)
                line(name, wall, cpu, f"{rss / 1024:.0f} MB peak")
                options = "--video v.mp4 --no-frames " if "video" in name else ""
                row(f"peak memory, 10,001 frames, {name}",
                    f"spp render ... {options}--set time.duration=1333.33",
                    f"{rss / 1024:.0f} MB ({wall:.0f} s)")
        if args.markdown:
            print(f"\nREADME rows ({time.strftime('%Y-%m-%d')}, load average {load[0]:.2f}):")
            print("\n".join(ROWS))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
