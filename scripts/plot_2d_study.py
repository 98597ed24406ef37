#!/usr/bin/python3
"""Figures like the paper's Figs. 2-8 (Vargas & McCarthy 2007) from tpd run folders.

Usage: /usr/bin/python3 scripts/plot_2d_study.py OUT_DIR RUN_DIR [RUN_DIR ...]
Each RUN_DIR needs frames.h5 and the bed study: series.csv and summary.json of a run whose case has
[output.analysis], or else analysis.csv / analysis.json from `tpd analyze RUN_DIR`.
Writes into OUT_DIR: fig2_<run>.png (temperature field and the above-average force chains, line width
proportional to force), fig3_<run>.png (temperature contours), fig4_<run>.png (P(f) at the analysed
times, linear and log bins), and fig5-fig8 with every run overlaid: <F>(t)/<F>(0), packing fraction,
<Z>(t) and <T>(t), <F> against <r^(3/2)> with the fitted line. Debian's python3-h5py and python3-matplotlib.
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
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def study(run):
    """The run's bed study: summary.json's "analysis", else tpd analyze's analysis.json."""
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    if "analysis" in summary:
        return summary["analysis"]
    with open(os.path.join(run, "analysis.json")) as f:
        return json.load(f)


def read_series(run):
    """Per-frame measures, time counted from the start of the heating."""
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    own = "analysis" in summary
    with open(os.path.join(run, "series.csv" if own else "analysis.csv")) as f:
        rows = list(csv.DictReader(f))
    s = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    if own:
        keep = s["time [s]"] >= summary["analysis"]["from"]
        s = {k: v[keep] for k, v in s.items()}
        s["time [s]"] = s["time [s]"] - summary["analysis"]["from"]
    return s


def last_frame(run):
    with h5py.File(os.path.join(run, "frames.h5"), "r") as f:
        k = f["time"].shape[0] - 1
        x = f["position"][k]
        r = f["radius"][k]
        T = f["temperature"][k] if "temperature" in f else np.zeros(len(r))
        off = f["contacts/offset"][:]
        pairs = f["contacts/pair"][off[k]:off[k + 1]]
        force = f["contacts/normal_force"][off[k]:off[k + 1]]
        return f["time"][k], x, r, T, pairs, force


def fig2_and_3(run, out):
    name = os.path.basename(os.path.normpath(run))
    t, x, r, T, pairs, force = last_frame(run)
    grain = pairs[:, 1] >= 0
    pairs, force = pairs[grain], force[grain]
    strong = force > force.mean()
    fig, ax = plt.subplots(figsize=(6, 5.5))
    discs = PatchCollection([Circle((xi[0], xi[1]), ri) for xi, ri in zip(x, r)], cmap="inferno")
    discs.set_array(T)
    ax.add_collection(discs)
    segments = [[x[i][:2], x[j][:2]] for i, j in pairs[strong]]
    ax.add_collection(LineCollection(segments, linewidths=2.5 * force[strong] / force[strong].max(), colors="cyan"))
    ax.set_aspect("equal")
    ax.autoscale_view()
    fig.colorbar(discs, ax=ax, label="T [K]")
    ax.set_title(f"{name}: t = {t:.0f} s, chains F > <F>", fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.savefig(os.path.join(out, f"fig2_{name}.png"), dpi=130, bbox_inches="tight")
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 5.5))
    c = ax.tricontourf(x[:, 0], x[:, 1], T, levels=20, cmap="inferno")
    fig.colorbar(c, ax=ax, label="T [K]")
    ax.set_aspect("equal")
    ax.set_title(f"{name}: temperature at t = {t:.0f} s")
    fig.savefig(os.path.join(out, f"fig3_{name}.png"), dpi=130, bbox_inches="tight")
    plt.close(fig)


def fig4(run, out):
    name = os.path.basename(os.path.normpath(run))
    a = study(run)
    fig, (lin, log) = plt.subplots(1, 2, figsize=(10, 4))
    for d in a["force_distributions"]:
        for ax, key in ((lin, "linear"), (log, "log")):
            e = np.array(d[key]["edges"])
            p = np.array(d[key]["density"])
            mid = 0.5 * (e[1:] + e[:-1])
            keep = p > 0
            ax.plot(mid[keep], p[keep], "o-", ms=3, label=f"t = {d['time']:.0f} s")
    lin.set_yscale("log")
    lin.set_xlabel("f = F/<F>")
    lin.set_ylabel("P(f)")
    log.set_xscale("log")
    log.set_yscale("log")
    log.set_xlabel("f = F/<F>")
    lin.legend()
    fig.suptitle(f"{name}: P(f), KS distance first-last {a['force_distribution_ks_first_last']:.3f}")
    fig.savefig(os.path.join(out, f"fig4_{name}.png"), dpi=130, bbox_inches="tight")
    plt.close(fig)


def overlays(runs, out):
    series = {os.path.basename(os.path.normpath(r)): read_series(r) for r in runs}
    panels = [
        ("fig5_mean_force.png", "mean_force_ratio [-]", "<F>(t)/<F>(0)"),
        ("fig6_packing_fraction.png", "solid_fraction [-]", "packing fraction"),
        ("fig7a_coordination.png", "coordination_without_rattlers [-]", "<Z> (rattlers left out)"),
        ("fig7b_mean_temperature.png", "mean_temperature [K]", "<T> [K]"),
    ]
    for file, key, label in panels:
        fig, ax = plt.subplots(figsize=(6, 4))
        for name, s in series.items():
            ax.plot(s["time [s]"], s[key], label=name)
        ax.set_xscale("symlog", linthresh=30.0)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
        fig.savefig(os.path.join(out, file), dpi=130, bbox_inches="tight")
        plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, s in series.items():
        x, y = s["mean_r_3_2 [m^1.5]"], s["mean_force [N]"]
        b, a = np.polyfit(x, y, 1)
        r2 = np.corrcoef(x, y)[0, 1] ** 2
        ax.plot(x, y, ".", ms=3, label=f"{name} (R^2 = {r2:.3f})")
        ax.plot(x, a + b * x, "k-", lw=0.8)
    ax.set_xlabel("<r^(3/2)> [m^1.5]")
    ax.set_ylabel("<F> [N]")
    ax.legend(fontsize=7)
    fig.savefig(os.path.join(out, "fig8_force_vs_r32.png"), dpi=130, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(plot_common.run(__doc__, [fig2_and_3, fig4], overlays))
