#!/usr/bin/python3
"""Figures like the paper's Figs. 9 and 10 (Vargas & McCarthy 2007) from tpd cycling runs.

Usage: /usr/bin/python3 scripts/plot_3d_study.py OUT_DIR RUN_DIR [RUN_DIR ...]
Each RUN_DIR needs frames.h5, cycles.csv and the fits cycles.phi_bed.fit.json and cycles.phi.fit.json
(`tpd fit RUN_DIR/cycles.csv --y phi_bed --out RUN_DIR/cycles.phi_bed.fit.json`, the same with phi). For a run that is
still going, set HDF5_USE_FILE_LOCKING=FALSE (the writer holds the lock); tpd fit needs 4 rows of cycles.csv.
Writes fig9_<run>.png: 3D views of the bed's back half (the wall and the front half cut away at y = 0, so
the cut shows the inside) coloured by temperature, at rest, mid-heating and mid-cooling of the first cycle
(1e4 s into each phase, where the cycling cases put their first log-spaced frame); fig10_packing.png: the whole bed's and the measuring cylinder's packing
fraction after every cycle with both fits, every run.
"""
import csv
import json
import os
import sys

import h5py
import matplotlib

import plot_common

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def cutaway_panel(ax, f, k, glued, vmin, vmax, title):
    """The bed's back half (y >= 0) seen from the front, so the cut plane y = 0 shows the inside: the
    cylinder wall and the front half of the grains are cut away. Mobile grains are coloured by
    temperature; the glued grains of the rough walls (the last len(glued) grains) are drawn grey."""
    x = f["position"][k]
    r = f["radius"][k]
    T = f["temperature"][k]
    n = len(r)
    mobile = np.arange(n) < n - glued
    keep = x[:, 1] >= 0.0
    extent = np.ptp(x[:, 0]) + 2.0 * r.max()   # [m] the bed's width
    height = x[:, 2].max() + r.max()          # [m]
    ax.set_box_aspect((extent, 0.5 * extent, height), zoom=1.2)
    ax.view_init(elev=12, azim=-90)
    # marker diameter in points: the grain's diameter over the bed's width times the axes' width
    width_pts = ax.get_position().width * ax.figure.get_figwidth() * 72.0 * 0.8
    size = (2.0 * r / extent * width_pts) ** 2
    wall = keep & ~mobile
    ax.scatter(x[wall, 0], x[wall, 1], x[wall, 2], s=size[wall], c="0.75", alpha=0.5, depthshade=False, edgecolors="none")
    grains = keep & mobile
    dots = ax.scatter(x[grains, 0], x[grains, 1], x[grains, 2], s=size[grains], c=T[grains], cmap="coolwarm",
                      vmin=vmin, vmax=vmax, depthshade=False, edgecolors="k", linewidths=0.1)
    ax.set_xlabel("x [m]", fontsize=7)
    ax.set_zlabel("z [m]", fontsize=7)
    ax.set_yticks([])
    ax.set_xticks([-0.015, 0.0, 0.015])
    ax.tick_params(labelsize=6)
    ax.set_title(title, fontsize=8)
    return dots


def first_cycle_times(run, frame_times):
    """Run times [s] of the first cycle's panels: at rest, mid-heating and mid-cooling (the first frame
    MID_PHASE after the phase's start, which the cases' log-spaced frames put there; the phase's end
    for a run without it), from summary.json, or for a run still going the first distinct frame times;
    and the start of each panel's phase."""
    distinct = sorted(set(float(t) for t in frame_times))
    path = os.path.join(run, "summary.json")
    if not os.path.exists(path):
        times = distinct[:3] if len(distinct) >= 3 else [distinct[0]] * 3
        return times, [times[0], times[0], times[1]]
    with open(path) as f:
        stages = json.load(f)["stages"]
    hot = next(s for s in stages if s["name"].endswith(".1.hot"))
    cold = next(s for s in stages if s["name"].endswith(".1.cold"))

    def mid(stage):
        wanted = stage["start_time"] + MID_PHASE
        return wanted if any(abs(t - wanted) <= 1e-9 * max(1.0, wanted) for t in distinct) else stage["end_time"]
    return [hot["start_time"], mid(hot), mid(cold)], [hot["start_time"], hot["start_time"], cold["start_time"]]


MID_PHASE = 1.0e4  # [s] the cycling cases' first log-spaced frame of every phase (output.first_frame)


def fig9(run, out):
    name = os.path.basename(os.path.normpath(run))
    with h5py.File(os.path.join(run, "frames.h5"), "r") as f:
        t = f["time"][:]
        glued = len(f["glued_wall"]) if "glued_wall" in f else 0
        times, starts = first_cycle_times(run, t)
        # the last frame at each time (a relaxed state may be recorded again at the same time)
        picks = [int(np.nonzero(np.abs(t - w) <= 1e-9 * max(1.0, w))[0][-1]) for w in times]
        T_all = f["temperature"][:]
        vmin, vmax = float(T_all.min()), float(T_all.max())
        fig = plt.figure(figsize=(12, 5))
        for i, (k, word) in enumerate(zip(picks, ["at rest", "heating", "cooling"])):
            ax = fig.add_subplot(1, 3, i + 1, projection="3d")
            into = f" ({t[k] - starts[i]:.0f} s into the phase)" if i else ""
            d = cutaway_panel(ax, f, k, glued, vmin, vmax, f"{word}, t = {t[k]:.0f} s{into}")
        fig.colorbar(d, ax=fig.axes, label="T [K]", shrink=0.6, pad=0.05)
        fig.suptitle(f"{name}: the first cycle, the bed's back half (wall and front half cut away at y = 0); "
                     "grey: the rough walls' glued grains", fontsize=9)
        fig.savefig(os.path.join(out, f"fig9_{name}.png"), dpi=120, bbox_inches="tight")
        plt.close(fig)


def fig10(runs, out):
    """Two panels: the whole bed's packing fraction (from its height) and the measuring cylinder's, after
    every cycle, each with its Mittag-Leffler and stretched-exponential fits (cycles.<column>.fit.json)."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    panels = (("phi_bed", "whole bed, from its height H = 2<z>"), ("phi", "measuring cylinder, 2 d from walls and surface"))
    for ax, (column, title) in zip(axes, panels):
        for run in runs:
            name = os.path.basename(os.path.normpath(run))
            with open(os.path.join(run, "cycles.csv")) as f:
                rows = list(csv.DictReader(f))
            n = np.array([float(r["cycle [-]"]) for r in rows])
            phi = np.array([float(r[f"{column} [-]"]) for r in rows])
            line, = ax.plot(n, phi, "o", ms=4, label=name)
            fit_file = os.path.join(run, f"cycles.{column}.fit.json")
            if not os.path.exists(fit_file):
                continue
            with open(fit_file) as f:
                fits = json.load(f)["fits"]
            for model, style in (("mittag-leffler", "-"), ("stretched-exponential", ":")):
                # a fit whose parameters the data do not determine (infinite standard errors, null in JSON) is not drawn
                if model in fits and fits[model].get("tau_se") is not None:
                    c = fits[model]["curve"]
                    shape = "alpha" if model == "mittag-leffler" else "b"  # the stretched exponent
                    ax.plot(c["x"], c["y"], style, color=line.get_color(), lw=1,
                            label=f"  {model}: {shape} {fits[model]['alpha']:.2f}, tau {fits[model]['tau']:.1f}")
        ax.set_xlabel("cycle n")
        ax.set_ylabel("packing fraction")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=6)
    fig.savefig(os.path.join(out, "fig10_packing.png"), dpi=130, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(plot_common.run(__doc__, [fig9], fig10))
