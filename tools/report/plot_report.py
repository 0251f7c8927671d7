#!/usr/bin/env python3
"""Renders the figures of a report folder written by imp_report.

Reads DIR/summary.json and the per-run series DIR/runs/<law>_<n>.csv (and _latency.csv,
_deadlines.csv of wall runs); writes every figure summary["figures"] names: the paper's Figs. 2-6
(fig2_xy.png ... fig6_index.png), the contact-region zoom of Fig. 2, per-law panels, V(t) and
V'(t), joint space and, for wall runs, the latency CDF and the deadline-miss timeline. Figs. 2-5
and the others show the first run of each law (as the paper shows one run); Fig. 6 averages J
over all runs of a law.
"""
import math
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


def fig_xy(series, styles, wall_x, out, title="Fig. 2: trajectory on the x-y plane", box=None):
    """The x-y paths, the desired one and the wall; `box` (x0, x1, y0, y1) zooms in."""
    fig, ax = plt.subplots(figsize=(6, 5))
    desired = next(iter(series.values()))
    ax.plot(desired["x_d_m"], desired["y_d_m"], color="0.6", lw=3, label="desired $x_d$")
    for law, s in series.items():
        style, color, label = styles[law]
        ax.plot(s["x_m"], s["y_m"], style, color=color, label=label)
    ax.axvline(wall_x, color="k", lw=2, label=f"wall $x_e$ = {wall_x:g} m")
    if box is not None:
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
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


def fig_contact_zoom(series, styles, wall_x, out):
    """Fig. 2 around the contact: the samples with a contact force, plus 5 mm around them."""
    xs, ys = [], []
    for s in series.values():
        for x, y, fx, fy in zip(s["x_m"], s["y_m"], s["f_x_N"], s["f_y_N"]):
            if abs(fx) + abs(fy) > 0:
                xs.append(x)
                ys.append(y)
    desired = next(iter(series.values()))
    if not xs:  # no contact: the wall's neighbourhood along the desired path
        xs, ys = [wall_x - 0.01, wall_x + 0.01], [min(desired["y_d_m"]), max(desired["y_d_m"])]
    margin = 0.005
    fig_xy(series, styles, wall_x, out, "Fig. 2, contact region",
           (min(xs + [wall_x]) - margin, max(xs + [wall_x]) + margin, min(ys) - margin,
            max(ys) + margin))


def fig_per_law(series, styles, out):
    """One row per law, each panel on its own scale (Hogan's hides PD and Tanh-D when shared)."""
    columns = [(("xi_x_m", "xi_y_m"), "$\\xi$ [m]"), (("f_x_N", "f_y_N"), "$f_e$ [N]"),
               (("tau1_Nm", "tau2_Nm"), "$\\tau$ [N m]")]
    fig, axes = plt.subplots(len(series), len(columns), figsize=(12, 2.6 * len(series)),
                             sharex=True, squeeze=False)
    for row, (law, s) in enumerate(series.items()):
        _, color, label = styles[law]
        for col, (keys, ylabel) in enumerate(columns):
            ax = axes[row][col]
            for key, style in zip(keys, ["-", "--"]):
                ax.plot(s["t_s"], s[key], style, color=color, label=key)
            ax.set_ylabel(ylabel)
            ax.set_title(label, fontsize="small")
            ax.grid(True, alpha=0.3)
            if row == 0:
                ax.legend(loc="best", fontsize="x-small")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def fig_lyapunov(series, styles, out):
    fig, (ax_v, ax_vd) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    for law, s in series.items():
        style, color, label = styles[law]
        ax_v.plot(s["t_s"], s["V"], style, color=color, label=label)
        ax_vd.plot(s["t_s"], s["V_dot"], style, color=color, label=label)
    if all(v > 0 for s in series.values() for v in s["V"]):
        ax_v.set_yscale("log")
    ax_vd.set_yscale("symlog", linthresh=1e-6)
    ax_v.set_ylabel("V (17)")
    ax_vd.set_ylabel("$\\dot V$ (20)")
    ax_v.set_title("Lyapunov function and its derivative")
    ax_v.legend(loc="best", fontsize="small")
    for ax in (ax_v, ax_vd):
        ax.grid(True, alpha=0.3)
    ax_vd.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fig_joints(series, styles, out):
    keys = ["q1_rad", "q2_rad", "qd1_rad_s", "qd2_rad_s"]
    labels = ["$q_1$ [rad]", "$q_2$ [rad]", "$\\dot q_1$ [rad/s]", "$\\dot q_2$ [rad/s]"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 5.5), sharex=True)
    for ax, key, ylabel in zip(axes.flat, keys, labels):
        drawn = False
        for law, s in series.items():
            style, color, label = styles[law]
            if any(not math.isnan(v) for v in s[key]):
                ax.plot(s["t_s"], s[key], style, color=color, label=label)
                drawn = True
        if not drawn:
            ax.text(0.5, 0.5, "JointState not recorded", ha="center", transform=ax.transAxes)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    axes[0][0].set_title("Joint space (JointState)")
    axes[0][0].legend(loc="best", fontsize="small")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def first_wall_run_per_law(summary, key):
    seen = {}
    for run in summary["runs"]:
        if run.get(key) and run["law"] not in seen:
            seen[run["law"]] = run[key]
    return seen


def fig_latency_cdf(summary, styles, folder, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for law, csv_name in first_wall_run_per_law(summary, "latency_csv").items():
        style, color, label = styles[law]
        values = sorted(read_series(os.path.join(folder, csv_name))["latency_us"])
        n = len(values)
        ax.plot(values, [(k + 1) / n for k in range(n)], style, color=color,
                label=f"{label}: p50 {values[n // 2]:.0f} µs, p99 {values[min(n - 1, n * 99 // 100)]:.0f} µs")
    ax.set_xscale("log")
    ax.set_xlabel("JointState stamp → JointCommand stamp [µs]")
    ax.set_ylabel("fraction of commands")
    ax.set_title("Latency CDF (wall clock)")
    ax.legend(loc="best", fontsize="small")
    ax.grid(True, alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fig_deadline_misses(summary, styles, folder, out):
    runs = first_wall_run_per_law(summary, "deadlines_csv")
    fig, axes = plt.subplots(len(runs), 1, figsize=(7, 3 * len(runs)), squeeze=False)
    for ax, (law, csv_name) in zip(axes[:, 0], runs.items()):
        with open(os.path.join(folder, csv_name), newline="") as f:
            rows = list(csv.DictReader(f))
        by_component = {}
        for r in rows:
            by_component.setdefault(r["component"], ([], []))
            by_component[r["component"]][0].append(float(r["t_s"]))
            by_component[r["component"]][1].append(int(r["deadline_missed"]))
        for i, (component, (t, n)) in enumerate(sorted(by_component.items())):
            ax.step(t, n, where="post", color=COLORS[i % len(COLORS)], label=component)
        ax.set_title(f"Deadline misses, {styles[law][2]} (Diagnostics, cumulative)")
        ax.set_ylabel("missed")
        ax.set_xlabel("t [s] since the first JointState")
        ax.legend(loc="best", fontsize="x-small")
        ax.grid(True, alpha=0.3)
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
    ours = {
        "fig2_contact_zoom.png": lambda out: fig_contact_zoom(series, styles, summary["wall_x_m"], out),
        "fig_per_law.png": lambda out: fig_per_law(series, styles, out),
        "fig_lyapunov.png": lambda out: fig_lyapunov(series, styles, out),
        "fig_joints.png": lambda out: fig_joints(series, styles, out),
        "fig_latency_cdf.png": lambda out: fig_latency_cdf(summary, styles, folder, out),
        "fig_deadline_misses.png": lambda out: fig_deadline_misses(summary, styles, folder, out),
    }
    for figure in summary.get("figures", []):
        if figure["file"] in ours:
            ours[figure["file"]](os.path.join(folder, figure["file"]))


if __name__ == "__main__":
    main()
