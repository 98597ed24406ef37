"""Work-precision figure of a `tpd study`: each error measure against wall time, log-log, one panel per
measure, one line per varied key (points labelled by value). Usage: plot_study.py STUDY.csv OUT.png [TITLE]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402,F401

MEASURES = [
    ("temperature_max_error [K]", "max |T - T_ref| [K]"),
    ("temperature_rms_error [K]", "RMS T - T_ref [K]"),
    ("mean_temperature_error [K]", "|<T> - <T>_ref| [K]"),
    ("mean_force_error [-]", "|<F> - <F>_ref| / <F>_ref"),
    ("packing_fraction_error [-]", "|phi - phi_ref|"),
    ("steady_time_error [-]", "|t_s - t_s,ref| / t_s,ref"),
]


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    reference = next((r for r in rows if r["run"] == "reference"), None)
    runs = [r for r in rows if r["run"] != "reference" and number(r["wall_time [s]"]) is not None]
    measures = [(c, label) for c, label in MEASURES if any(number(r.get(c, "")) is not None for r in runs)]
    if not measures:
        print("plot_study.py: no run with errors to draw")
        return 1
    cols = min(3, len(measures))
    nrows = (len(measures) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.8 * nrows), squeeze=False)
    # A line per varied key; in a --grid study a line per combination of the other keys, its points the
    # first key's values.
    def line_of(r):
        if r["key"] != "grid":
            return r["key"], r["value"]
        parts = [p.strip() for p in r["settings"].split(", ")]
        return ", ".join(parts[1:]) or "grid", parts[0].split("=", 1)[-1]
    keys = []
    for r in runs:
        if line_of(r)[0] not in keys:
            keys.append(line_of(r)[0])
    for ax, (column, label) in zip(axes.flat, measures):
        for key in keys:
            pts = [(number(r["wall_time [s]"]), number(r[column]), line_of(r)[1]) for r in runs if line_of(r)[0] == key]
            pts = [(t, e, v) for t, e, v in pts if e is not None and e > 0]  # an error of 0 has no place on a log axis
            if not pts:
                continue
            xs = [t for t, _, _ in pts]
            ys = [e for _, e, _ in pts]
            ax.plot(xs, ys, "o-", label=key.replace('"', ""))
            for x, y, v in zip(xs, ys, [v for _, _, v in pts]):
                ax.annotate(v.replace('"', ""), (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
        if reference is not None and number(reference["wall_time [s]"]) is not None:
            ax.axvline(number(reference["wall_time [s]"]), color="grey", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_yscale("log")
        # Labels at 1, 2 and 5 times the powers of ten: a study often spans less than a decade.
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_locator(matplotlib.ticker.LogLocator(subs=[2.0, 5.0]))
            axis.set_minor_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
            axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.tick_params(axis="both", which="both", labelsize=7)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(label)
        ax.grid(True, which="both", lw=0.3)
    for ax in list(axes.flat)[len(measures):]:
        ax.set_visible(False)
    axes.flat[0].legend(fontsize=7)
    title = sys.argv[3] if len(sys.argv) > 3 else sys.argv[1]
    fig.suptitle(f"{title} (dashed: the reference's wall time; errors of 0 not drawn)", fontsize=9)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=130)
    print(f"figure: {sys.argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
