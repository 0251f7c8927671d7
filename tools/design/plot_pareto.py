#!/usr/bin/env python3
"""Pareto plot of an imp_design sweep: tracking error |xi|L2 (29) against the peak contact force,
one point per design as configured ("nominal" rows of sweep.csv), the non-dominated front
joined, designs that fail the check or diverge marked x, designs that saturate the torque ringed.

usage: plot_pareto.py SWEEP_CSV OUT_PNG
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    rows = [r for r in csv.DictReader(open(csv_path)) if r["run"] == "nominal"]
    points = []
    for r in rows:
        xi, f = float(r["xi_L2_m"]), float(r["f_max_N"])
        stable = r["check"] != "FAIL" and r["ran"] == "1" and math.isfinite(xi) and math.isfinite(f)
        saturating = r["ran"] == "1" and float(r["saturation_s"]) > 0
        points.append((f, xi, stable, saturating, r["law"], r["design"]))
    fig, ax = plt.subplots(figsize=(7, 5))
    laws = sorted({p[4] for p in points})
    colours = {law: "C%d" % i for i, law in enumerate(laws)}
    for f, xi, stable, saturating, law, _ in points:
        if not (math.isfinite(f) and math.isfinite(xi)):
            continue
        ax.scatter([f], [xi], marker="o" if stable else "x", color=colours[law], s=30,
                   label=law)
        if saturating:
            ax.scatter([f], [xi], marker="o", facecolors="none", edgecolors="k", s=120)
    ok = sorted((f, xi) for f, xi, s, sat, _, _ in points if s and not sat)
    front, best = [], math.inf
    for f, xi in ok:
        if xi < best:
            front.append((f, xi))
            best = xi
    if front:
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1, label="Pareto front")
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    unique["fails check / diverges"] = plt.Line2D([], [], marker="x", ls="", color="grey")
    unique["saturates torque"] = plt.Line2D([], [], marker="o", ls="", mfc="none", mec="k",
                                            ms=10)
    ax.legend(unique.values(), unique.keys(), fontsize=8)
    ax.set_xlabel("max |f_e| [N]")
    ax.set_ylabel("||xi||_L2 (29) [m]")
    ax.set_title("imp_design sweep: tracking error against contact force")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
