#!/usr/bin/python3
"""The Python module's overhead (issue 22): spp.simulate against spp simulate
on the same 10^7 RK4 steps (scenes/bench/rk4_1e7.toml, 10^4 samples):

  /usr/bin/python3 bench/python_overhead.py [--build build] [--repeat 3]

Each is timed from outside as a whole process, best of --repeat: the
program writing its CSV, and an interpreter that imports spp and calls
spp.simulate (its start-up and import printed apart). Both run one after
the other, alternately, so that the machine's load falls on both alike.
Nothing here asserts a time.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "scenes/bench/rk4_1e7.toml")
PYTHON = "/usr/bin/python3"  # the interpreter the module is built for
CHILD = """
import sys, time
start = time.perf_counter()
import spp
imported = time.perf_counter()
cpu = time.process_time()  # every thread of the process: the run's own included
traj = spp.simulate(spp.load_scene(sys.argv[1]), every=0.01)
done = time.perf_counter()
print(f"{imported - start} {done - imported} {time.process_time() - cpu} {len(traj)}")
"""


def timed(command, env=None):
    """(wall s, CPU s, stdout) of one process."""
    start = time.perf_counter()
    with tempfile.TemporaryFile() as out:
        process = subprocess.Popen(command, stdout=out, stderr=subprocess.PIPE, env=env)
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit(f"bench: {' '.join(command)} failed: {process.stderr.read().decode()}")
        out.seek(0)
        return wall, usage.ru_utime + usage.ru_stime, out.read().decode()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    spp = os.path.join(args.build, "spp")
    env = dict(os.environ, PYTHONPATH=os.path.join(args.build, "python"))
    load = os.getloadavg()
    print(f"spp python overhead, {time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} cores, "
          f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    cli, py, calls, starts = [], [], [], []
    with tempfile.TemporaryDirectory(prefix="spp-bench-") as work:
        csv = os.path.join(work, "run.csv")
        for _ in range(args.repeat):
            cli.append(timed([spp, "simulate", SCENE, "--csv", csv, "--quiet"])[:2])
            # The program's start-up alone (its shared libraries, OSMesa's among them): no steps.
            starts.append(timed([spp, "simulate", SCENE, "--csv", csv, "--quiet", "--set",
                                 "time.transient=0.0", "--set", "time.duration=0.0"])[:2])
            wall, cpu, out = timed([PYTHON, "-c", CHILD, SCENE], env)
            imported, call, call_cpu, samples = out.split()
            py.append((wall, cpu))
            calls.append((float(call), float(call_cpu), float(imported), int(samples)))
    best_cli, best_py, start = min(cli), min(py), min(starts)
    call, call_cpu, imported, samples = min(calls)
    print(f"  spp simulate --csv (10^7 steps)     {best_cli[0]:7.3f} s wall {best_cli[1]:7.3f} s CPU")
    print(f"  python3 -c 'spp.simulate(...)'      {best_py[0]:7.3f} s wall {best_py[1]:7.3f} s CPU"
          f"  ({best_py[0] / best_cli[0]:.3f} x)")
    print(f"    of which the call alone           {call:7.3f} s wall {call_cpu:7.3f} s CPU"
          f"  ({call / best_cli[0]:.3f} x the program's wall, {call_cpu / best_cli[1]:.3f} x its CPU)")
    run_wall, run_cpu = best_cli[0] - start[0], best_cli[1] - start[1]
    print(f"  the program less its start-up       {run_wall:7.3f} s wall {run_cpu:7.3f} s CPU"
          f"  (start-up {start[0]:.3f} s): the call is {call / run_wall:.3f} x its wall, "
          f"{call_cpu / run_cpu:.3f} x its CPU")
    print(f"    import spp (numpy included)       {imported:7.3f} s; {samples} samples")


if __name__ == "__main__":
    main()
