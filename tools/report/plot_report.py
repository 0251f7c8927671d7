#!/usr/bin/env python3
"""Renders the paper's Figs. 2-6 from a report folder written by imp_report.

Reads DIR/summary.json and the per-run series DIR/runs/<law>_<n>.csv; writes DIR/fig2_xy.png,
fig3_impedance_error.png, fig4_forces.png, fig5_torques.png and fig6_index.png. Figs. 2-5 show the
first run of each law (as the paper shows one run); Fig. 6 averages J over all runs of a law.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# Curves are labelled from summary.json (each law's registry label) and styled by the law's place
# in summary["laws"] (the registry's order), so a new law needs nothing here.
STYLES = ["-", "--", ":", "-."]
COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown",
          "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]


def law_styles(summary):
    """{law name: (line style, color, label)} in the order of summary["laws"]."""
    return {law["law"]: (STYLES[i % len(STYLES)], COLORS[i % len(COLORS)],
                         law.get("label", law["law"]))
            for i, law in enumerate(summary["laws"])}


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: empty series")
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def first_run_per_law(summary, folder):
    seen = {}
    for run in summary["runs"]:
        if run["law"] not in seen:
            seen[run["law"]] = read_series(os.path.join(folder, run["csv"]))
    return {law["law"]: seen[law["law"]] for law in summary["laws"] if law["law"] in seen}


def fig_xy(series, styles, wall_x, out):
    fig, ax = plt.subplots(figsize=(6, 5))
    desired = next(iter(series.values()))
    ax.plot(desired["x_d_m"], desired["y_d_m"], color="0.6", lw=3, label="desired $x_d$")
    for law, s in series.items():
        style, color, label = styles[law]
        ax.plot(s["x_m"], s["y_m"], style, color=color, label=label)
    ax.axvline(wall_x, color="k", lw=2, label=f"wall $x_e$ = {wall_x:g} m")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Fig. 2: trajectory on the x-y plane")
    ax.legend(loc="best", fontsize="small")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fig_pairs(series, styles, keys, ylabels, title, out, limits=None):
    fig, axes = plt.subplots(len(keys), 1, figsize=(7, 2.6 * len(keys)), sharex=True)
    for i, (ax, key) in enumerate(zip(axes, keys)):
        for law, s in series.items():
            style, color, label = styles[law]
            ax.plot(s["t_s"], s[key], style, color=color, label=label)
        if limits is not None:
            for sign in (-1, 1):
                ax.axhline(sign * limits[i], color="r", lw=1, ls="-.",
                           label="Table 1 limit" if sign > 0 else None)
        ax.set_ylabel(ylabels[i])
        ax.grid(True, alpha=0.3)
    axes[0].set_title(title)
    axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fig_index(summary, styles, folder, out):
    fig, (ax_t, ax_bar) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [3, 1]})
    for law in summary["laws"]:
        runs = [r for r in summary["runs"] if r["law"] == law["law"]]
        curves = [read_series(os.path.join(folder, r["csv"])) for r in runs]
        n = min(len(c["J"]) for c in curves)
        mean_j = [sum(c["J"][k] for c in curves) / len(curves) for k in range(n)]
        style, color, label = styles[law["law"]]
        ax_t.plot(curves[0]["t_s"][:n], mean_j, style, color=color,
                  label=f"{label} ({len(curves)} run(s))")
    ax_t.set_xlabel("t [s]")
    ax_t.set_ylabel("J (31)")
    ax_t.set_title("Fig. 6: interaction index, mean over runs")
    ax_t.legend(loc="best", fontsize="small")
    ax_t.grid(True, alpha=0.3)
    names = [styles[law["law"]][2].split(" (")[0] for law in summary["laws"]]
    ax_bar.bar(names, [law["J_mean"] for law in summary["laws"]],
               color=[styles[law["law"]][1] for law in summary["laws"]])
    ax_bar.set_ylabel("time mean of J")
    ax_bar.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: plot_report.py REPORT_DIR")
    folder = sys.argv[1]
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    series = first_run_per_law(summary, folder)
    styles = law_styles(summary)
    fig_xy(series, styles, summary["wall_x_m"], os.path.join(folder, "fig2_xy.png"))
    fig_pairs(series, styles, ["xi_x_m", "xi_y_m", "xi_dot_x_m_s", "xi_dot_y_m_s"],
              ["$\\xi_x$ [m]", "$\\xi_y$ [m]", "$\\dot\\xi_x$ [m/s]", "$\\dot\\xi_y$ [m/s]"],
              "Fig. 3: impedance error and its derivative",
              os.path.join(folder, "fig3_impedance_error.png"))
    fig_pairs(series, styles, ["f_x_N", "f_y_N"], ["$f_x$ [N]", "$f_y$ [N]"],
              "Fig. 4: interaction forces", os.path.join(folder, "fig4_forces.png"))
    fig_pairs(series, styles, ["tau1_Nm", "tau2_Nm"], ["$\\tau_1$ shoulder [N m]", "$\\tau_2$ elbow [N m]"],
              "Fig. 5: applied torques", os.path.join(folder, "fig5_torques.png"),
              limits=summary["tau_limit_Nm"])
    fig_index(summary, styles, folder, os.path.join(folder, "fig6_index.png"))


if __name__ == "__main__":
    main()
