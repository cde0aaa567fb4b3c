#!/usr/bin/python3
"""Fig 4 of Tarama & Ohta with spp.sweep: the frequency omega/omega0 of the
circular-drift, zigzag-1 and zigzag-2 branches against the gravity-like
force g at gamma = 3, kappa = 0.2 (scenes/paper/fig4_frequency_gravity.toml,
each branch followed up and down in g), drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/fig4_scan.py [OUT.png] [--steps N]

--steps makes the scan coarser (the file has 45 values of g): a quick look.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display: write the figure to a file
import matplotlib.pyplot as plt  # noqa: E402

import spp  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SWEEP = os.path.join(ROOT, "scenes", "paper", "fig4_frequency_gravity.toml")
STYLE = {"circular-drift": "C0", "zigzag-1": "C1", "zigzag-2": "C2"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default="out/fig4_scan.png")
    parser.add_argument("--steps", type=int, help="values of g (default: the file's 45)")
    args = parser.parse_args()
    overrides = {} if args.steps is None else {"sweep.x.steps": args.steps}
    table = spp.sweep(SWEEP, progress=lambda done, total: print(
        f"\rfig4: {done:.0f}/{total:.0f} runs", end="", file=sys.stderr), **overrides)
    print(file=sys.stderr)
    fig, ax = plt.subplots(figsize=(6, 4.5), dpi=120)
    for motion, colour in STYLE.items():
        on = table.motion == motion
        ax.plot(table.x[on], table.omega_over_omega0[on], "o", ms=4, color=colour, label=motion)
    ax.set_xlabel("$g$")
    ax.set_ylabel(r"$\omega/\omega_0$")
    ax.set_title(r"Fig 4: gravity, $\gamma = 3$, $\kappa = 0.2$")
    ax.legend(frameon=False)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, bbox_inches="tight")
    print(f"fig4: wrote {args.out} ({len(table)} runs)")


if __name__ == "__main__":
    main()
