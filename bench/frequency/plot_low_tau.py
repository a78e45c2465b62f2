#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: The seakeep authors
"""The figure "Across tau = 1/4" of docs/validation.md from bench/frequency/low_tau_sweeps' CSV:
heave and pitch added mass and damping of Journee III at Fr 0.2 against omega' = omega sqrt(L/g),
the beach radiation condition at every frequency and the shifted collocation where tau > 1/4.

usage: plot_low_tau.py CSV PNG
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    rows = {}
    with open(csv_path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows.setdefault(r["method"], []).append({k: (v if k == "method" else float(v)) for k, v in r.items()})
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    labels = {"a33": "a33 / m", "b33": "b33 / (m sqrt(g/L))", "a55": "a55 / (m L^2)", "b55": "b55 / (m L^2 sqrt(g/L))"}
    style = {"beach": ("C0", "o-", "beach (every frequency)"), "shifted": ("C3", "s--", "shifted collocation (tau > 1/4)")}
    for ax, key in zip(axes.flat, ["a33", "b33", "a55", "b55"]):
        for method, data in rows.items():
            data = sorted(data, key=lambda r: r["omega_nd"])
            color, marker, label = style[method]
            ax.plot([r["omega_nd"] for r in data], [r[key] for r in data], marker, color=color, label=label, ms=3)
        ax.axvline(1.25, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel(labels[key])
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("omega sqrt(L/g)   (tau = 0.2 omega sqrt(L/g); dotted: tau = 1/4)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Journee III, Fr 0.2, Neumann-Kelvin: across tau = 1/4")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:3])
