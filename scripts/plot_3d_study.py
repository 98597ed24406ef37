#!/usr/bin/python3
"""Figures like the paper's Figs. 9 and 10 (Vargas & McCarthy 2007) from tpd cycling runs.

Usage: /usr/bin/python3 scripts/plot_3d_study.py OUT_DIR RUN_DIR [RUN_DIR ...]
Each RUN_DIR needs frames.h5, cycles.csv and the fits cycles.phi_bed.fit.json and cycles.phi.fit.json
(`tpd fit RUN_DIR/cycles.csv --y phi_bed --out RUN_DIR/cycles.phi_bed.fit.json`, the same with phi). For a run that is
still going, set HDF5_USE_FILE_LOCKING=FALSE (the writer holds the lock); tpd fit needs 4 rows of cycles.csv.
Writes fig9_<run>.png: a vertical slice through the cylinder's axis (the grains the plane y = 0 cuts,
drawn as their cross-sections) coloured by temperature, at rest, at the end of the first heating and at
the end of the first cooling; fig10_packing.png: the whole bed's and the measuring cylinder's packing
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
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def slice_panel(ax, f, k, vmin, vmax, title):
    x = f["position"][k]
    r = f["radius"][k]
    T = f["temperature"][k]
    cut = np.abs(x[:, 1]) < r
    rho = np.sqrt(np.maximum(r[cut] ** 2 - x[cut, 1] ** 2, 0.0))
    discs = PatchCollection([Circle((a, c), s) for a, c, s in zip(x[cut, 0], x[cut, 2], rho)], cmap="coolwarm")
    discs.set_array(T[cut])
    discs.set_clim(vmin, vmax)
    ax.add_collection(discs)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("x [m]")
    return discs


def first_cycle_times(run, frame_times):
    """Run times [s] of the start of the first heating and the ends of the first heating and cooling:
    from summary.json, or for a run still going the first three distinct frame times (frames are
    written at the start and end of every phase)."""
    path = os.path.join(run, "summary.json")
    if not os.path.exists(path):
        distinct = sorted(set(float(t) for t in frame_times))
        return distinct[:3] if len(distinct) >= 3 else [distinct[0]] * 3
    with open(path) as f:
        stages = json.load(f)["stages"]
    hot = next(s for s in stages if s["name"].endswith(".1.hot"))
    cold = next(s for s in stages if s["name"].endswith(".1.cold"))
    return [hot["start_time"], hot["end_time"], cold["end_time"]]


def fig9(run, out):
    name = os.path.basename(os.path.normpath(run))
    with h5py.File(os.path.join(run, "frames.h5"), "r") as f:
        t = f["time"][:]
        # the last frame at each time (a relaxed state may be recorded again at the same time)
        picks = [int(np.nonzero(np.abs(t - w) <= 1e-9 * max(1.0, w))[0][-1]) for w in first_cycle_times(run, t)]
        T_all = f["temperature"][:]
        vmin, vmax = float(T_all.min()), float(T_all.max())
        fig, axes = plt.subplots(1, 3, figsize=(11, 5), sharey=True)
        labels = ["at rest", "end of the first heating", "end of the first cooling"]
        for ax, k, label in zip(axes, picks, labels):
            d = slice_panel(ax, f, k, vmin, vmax, f"{label}, t = {t[k]:.0f} s")
        axes[0].set_ylabel("z [m]")
        fig.colorbar(d, ax=axes, label="T [K]", shrink=0.8)
        fig.suptitle(f"{name}: slice y = 0", fontsize=9)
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
                    ax.plot(c["x"], c["y"], style, color=line.get_color(), lw=1,
                            label=f"  {model}: alpha {fits[model]['alpha']:.2f}, tau {fits[model]['tau']:.1f}")
        ax.set_xlabel("cycle n")
        ax.set_ylabel("packing fraction")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=6)
    fig.savefig(os.path.join(out, "fig10_packing.png"), dpi=130, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(plot_common.run(__doc__, [fig9], fig10))
