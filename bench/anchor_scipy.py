#!/usr/bin/python3
"""The anchors spp's speed is held against: the same work in scipy + matplotlib.

  anchor_scipy.py render N OUT_DIR   N frames of scenes/gravity/zigzag1.toml at 1280x720
  anchor_scipy.py point              one Fig 1(a) sweep point, as spp's exact path runs it

Prints one JSON object. Written the way a scientist would: scipy's solve_ivp
(Dormand-Prince, the same tolerances as spp's) with dense output, and a
matplotlib figure redrawn for every frame with the same elements as spp's
particle view: grid, fading trail of 30 time units, the deformed body, its long
axis n, the velocity arrow, the force indicator and the labels.
"""
import json
import math
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Ellipse, FancyArrow  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

# scenes/gravity/zigzag1.toml and the model's defaults.
GAMMA, KAPPA, A, B, G = 3.0, 0.2, -1.0, -0.5, 1.2
V0, S0 = (0.5, 0.1), (0.1, 0.0)
TRANSIENT, DURATION = 500.0, 100.0
FPS, SPEED, TRAIL, VIEW = 30.0, 4.0, 30.0, 14.0
RADIUS, DEFORMATION, VELOCITY = 0.45, 0.5, 0.6


def rhs(_t, y, gamma=GAMMA, kappa=KAPPA, g=G):
    _, _, v1, v2, s11, s12 = y
    growth = gamma - (v1 * v1 + v2 * v2)
    return [
        v1,
        v2,
        growth * v1 - A * (s11 * v1 + s12 * v2),
        growth * v2 - A * (s12 * v1 - s11 * v2) - g,
        -kappa * s11 + 0.5 * B * (v1 * v1 - v2 * v2),
        -kappa * s12 + B * v1 * v2,
    ]


def integrate(t_end, **params):
    return solve_ivp(lambda t, y: rhs(t, y, **params), (0.0, t_end),
                     [0.0, 0.0, V0[0], V0[1], S0[0], S0[1]], method="RK45",
                     rtol=1e-9, atol=1e-12, dense_output=True)


def render(frames, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    start = time.perf_counter()
    every = SPEED / FPS
    end = TRANSIENT + (frames - 1) * every
    solution = integrate(end)
    substeps = max(1, math.ceil(every / 0.05))
    trail_t = np.arange(TRANSIENT - TRAIL, end + 1e-9, every / substeps)
    trail = solution.sol(trail_t)
    integrated = time.perf_counter()

    fig = plt.figure(figsize=(12.8, 7.2), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    for k in range(frames):
        t = TRANSIENT + k * every
        x, y, v1, v2, s11, s12 = solution.sol(t)
        ax.clear()
        ax.set_axis_off()
        half_h = VIEW / 2
        half_w = half_h * 1280 / 720
        ax.set_xlim(x - half_w, x + half_w)
        ax.set_ylim(y - half_h, y + half_h)
        for gx in np.arange(math.floor(x - half_w), x + half_w + 1):
            ax.axvline(gx, color="#e6e6e6", lw=1)
        for gy in np.arange(math.floor(y - half_h), y + half_h + 1):
            ax.axhline(gy, color="#e6e6e6", lw=1)
        keep = (trail_t <= t + 1e-9) & (trail_t >= t - TRAIL)
        px, py, tt = trail[0][keep], trail[1][keep], trail_t[keep]
        if len(px) > 1:
            segments = np.stack([np.column_stack([px[:-1], py[:-1]]),
                                 np.column_stack([px[1:], py[1:]])], axis=1)
            alpha = 0.9 * (1 - np.clip((t - tt[1:]) / TRAIL, 0, 1))
            colors = np.zeros((len(alpha), 4))
            colors[:, :3] = (0.0, 0.45, 0.70)
            colors[:, 3] = alpha
            ax.add_collection(LineCollection(segments, colors=colors, linewidths=2))
        s = 2 * math.hypot(s11, s12)
        theta = 0.5 * math.atan2(s12, s11)
        aspect = math.exp(DEFORMATION * s)
        major, minor = 2 * RADIUS * math.sqrt(aspect), 2 * RADIUS / math.sqrt(aspect)
        ax.add_patch(Ellipse((x, y), major, minor, angle=math.degrees(theta),
                             facecolor="#56b4e9", edgecolor="#0a3d62", lw=1.5))
        n = np.array([math.cos(theta), math.sin(theta)]) * major * 0.65
        ax.plot([x - n[0], x + n[0]], [y - n[1], y + n[1]], color="black", lw=1.2)
        ax.add_patch(FancyArrow(x, y, VELOCITY * v1, VELOCITY * v2, width=0.04,
                                head_width=0.2, length_includes_head=True, color="#d55e00"))
        ax.add_patch(FancyArrow(x + half_w - 1.0, y - half_h + 2.0, 0, -1.0, width=0.03,
                                head_width=0.15, length_includes_head=True, color="#444444"))
        ax.text(0.01, 0.97, "Zigzag-1 under a gravity-like force", transform=ax.transAxes,
                fontsize=14, va="top")
        ax.text(0.99, 0.97, f"t = {t:.2f}", transform=ax.transAxes, fontsize=14, va="top",
                ha="right")
        ax.text(0.01, 0.02, f"γ = {GAMMA:g}   κ = {KAPPA:g}   g = {G:g}",
                transform=ax.transAxes, fontsize=12)
        fig.savefig(os.path.join(out_dir, f"frame_{k:05d}.png"), dpi=100)
    plt.close(fig)
    done = time.perf_counter()
    print(json.dumps({"frames": frames, "integrate_s": integrated - start,
                      "draw_s": done - integrated,
                      "frames_per_s": frames / (done - start)}))


def point():
    # gamma = 3, g = 1.2 of Fig 1(a): transient 1500, window 500 sampled every 0.01.
    start = time.perf_counter()
    solution = integrate(2000.0)
    window = np.arange(1500.0, 2000.0 + 1e-9, 0.01)
    y = solution.sol(window)
    speed = np.hypot(y[2], y[3])
    phi = np.unwrap(np.arctan2(y[3], y[2]))
    done = time.perf_counter()
    print(json.dumps({"seconds": done - start, "steps": int(solution.t.size),
                      "samples": int(window.size), "v_mean": float(speed.mean()),
                      "phi_range": float(phi.max() - phi.min())}))


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "render":
        render(int(sys.argv[2]), sys.argv[3])
    elif len(sys.argv) == 2 and sys.argv[1] == "point":
        point()
    else:
        sys.exit(__doc__)
