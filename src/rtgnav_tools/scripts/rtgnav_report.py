#!/usr/bin/python3
"""rtgnav report DIR: the plots of a `rtgnav mission --out DIR` run, from its files.

Reads DIR/metrics.json, DIR/<planner>.csv (one per planner run) and DIR/terrain.csv, and
writes DIR/power.png (planned and measured power against the cap: the paper's Fig. 5/7),
DIR/paths.png (the driven paths over the terrain), DIR/tracking.png (cross-track and speed
errors: Fig. 6) and DIR/soc.png (state of charge). Debian's python3-matplotlib only.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"energy": "tab:green", "baseline": "tab:red", "speedcap": "tab:blue"}


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]} if rows else {}


def read_terrain(path):
    with open(path) as f:
        words = f.readline().lstrip("# ").split()
    meta = {words[i]: float(words[i + 1]) for i in range(0, len(words), 2)}
    return meta, np.loadtxt(path, delimiter=",", comments="#")


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: rtgnav report DIR (a `rtgnav mission --out DIR` directory)")
    out = argv[1]
    try:
        with open(os.path.join(out, "metrics.json")) as f:
            metrics = json.load(f)
    except (OSError, ValueError) as error:
        sys.exit(f"rtgnav report: {out}/metrics.json: {error}")
    if isinstance(metrics, dict):
        metrics = [metrics]
    runs = []
    for m in metrics:
        path = os.path.join(out, m["planner"] + ".csv")
        if not os.path.exists(path):
            sys.exit(f"rtgnav report: {path} is missing")
        runs.append((m, read_series(path)))
    cap = metrics[0]["power_limit_w"]

    fig, ax = plt.subplots(figsize=(10, 4.5))
    for m, s in runs:
        c = COLOURS.get(m["planner"], None)
        ax.plot(s["t"], s["measured_power_w"], color=c, lw=1.0, label=f"{m['planner']}: measured (P_tmax {m['p_tmax_w']:.1f} W)")
        ax.plot(s["t"], s["planned_power_w"], color=c, lw=1.0, ls="--", label=f"{m['planner']}: planned (P_pmax {m['p_pmax_w']:.1f} W)")
    ax.axhline(cap, color="black", lw=1.2, label=f"cap {cap:.0f} W")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("power drawn P_cons [W]")
    ax.set_title("Power over the mission: planned and measured against the cap")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "power.png"), dpi=120)

    meta, heights = read_terrain(os.path.join(out, "terrain.csv"))
    fig, ax = plt.subplots(figsize=(8, 6))
    step = meta["step"]
    extent = [meta["origin_x"], meta["origin_x"] + step * (heights.shape[1] - 1),
              meta["origin_y"], meta["origin_y"] + step * (heights.shape[0] - 1)]
    image = ax.imshow(heights, origin="lower", extent=extent, cmap="gray")
    fig.colorbar(image, ax=ax, label="terrain height [m]", fraction=0.046 * heights.shape[0] / heights.shape[1], pad=0.04)
    for m, s in runs:
        ax.plot(s["x"], s["y"], color=COLOURS.get(m["planner"], None), lw=1.5,
                label=f"{m['planner']} ({'reached' if m['reached_goal'] else m['ending']}, {m['duration_s']:.0f} s)")
    ax.plot(meta["start_x"], meta["start_y"], "o", color="gold", ms=9, label="start")
    ax.plot(meta["goal_x"], meta["goal_y"], "*", color="gold", ms=14, label="goal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Driven paths over the terrain")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "paths.png"), dpi=120)

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for m, s in runs:
        c = COLOURS.get(m["planner"], None)
        top.plot(s["t"], s["lateral_error_m"], color=c, lw=1.0, label=f"{m['planner']} (RMS {m['e_y_rms_m']:.3f} m)")
        bottom.plot(s["t"], s["speed_error_m_s"], color=c, lw=1.0, label=f"{m['planner']} (RMS {m['e_vx_rms_m_s']:.3f} m/s)")
    top.set_ylabel("cross-track error e_y [m]")
    bottom.set_ylabel("speed error e_vx [m/s]")
    bottom.set_xlabel("time [s]")
    top.set_title("Tracking errors against the trajectory being tracked")
    for a in (top, bottom):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tracking.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(10, 3.5))
    for m, s in runs:
        ax.plot(s["t"], 100 * s["soc"], color=COLOURS.get(m["planner"], None), lw=1.2, label=m["planner"])
    ax.set_xlabel("time [s]")
    ax.set_ylabel("state of charge [%]")
    ax.set_title("Battery state of charge")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "soc.png"), dpi=120)
    print(f"plots: {', '.join(os.path.join(out, n) for n in ('power.png', 'paths.png', 'tracking.png', 'soc.png'))}")


if __name__ == "__main__":
    main(sys.argv)
