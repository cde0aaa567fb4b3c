#!/usr/bin/python3
"""A trajectory with spp.simulate, and its angles phi (of the velocity) and
psi (of the elongation relative to it) against t, drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/trajectory_angles.py [OUT.png]
        [--scene scenes/gravity/zigzag1.toml] [--duration T]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # no display: write the figure to a file
import matplotlib.pyplot as plt  # noqa: E402

import spp  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default="out/trajectory_angles.png")
    parser.add_argument("--scene", default=os.path.join(ROOT, "scenes/gravity/zigzag1.toml"))
    parser.add_argument("--duration", type=float, help="time.duration (default: the scene's)")
    args = parser.parse_args()
    overrides = {} if args.duration is None else {"time.duration": args.duration}
    scene = spp.load_scene(args.scene, **overrides)
    traj = spp.simulate(scene, every=0.01)
    fig, ax = plt.subplots(figsize=(7, 3.5), dpi=120)
    ax.plot(traj.t, traj.phi, lw=1, label=r"$\phi$")
    ax.plot(traj.t, traj.psi, lw=1, label=r"$\psi$")
    ax.set_xlabel("$t$")
    ax.set_ylabel("angle (rad)")
    ax.set_title(scene.title or scene.path)
    ax.legend(frameon=False)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, bbox_inches="tight")
    print(f"trajectory: wrote {args.out} ({len(traj)} samples)")


if __name__ == "__main__":
    main()
