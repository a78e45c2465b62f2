#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: The seakeep authors
"""Figures of docs/validation.md from bench/wigley_sweeps' CSV files: per hull and Froude number,
coefficients against omega' = omega sqrt(L/g), exciting forces and motions against lambda/L
(the thesis's ch. 6 layout), Neumann-Kelvin, double body and strip theory; and one figure of the
Timman-Newman pairs (a35 with -a53, b35 with -b53).

usage: plot_wigley_sweeps.py CSV_DIR OUT_DIR
"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"neumann-kelvin": ("C0", "-", "3-D Rankine, Neumann-Kelvin"),
         "double-body": ("C3", "-", "3-D Rankine, double body"),
         "strip": ("k", "--", "strip theory (STF)")}


def read(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows.setdefault(r["method"], []).append({k: (v if k == "method" else float(v)) for k, v in r.items()})
    return rows


def sweep_figure(rows, title, out):
    panels = [("omega_nd", q) for q in ("a33", "b33", "a55", "b55", "a35", "b35", "a53", "b53")]
    panels += [("lambda_L", q) for q in ("x3", "x3_deg", "x5", "x5_deg", "xi3", "xi3_deg", "xi5", "xi5_deg")]
    labels = {"x3": "|X3|/(ρgA_wp)", "x5": "|X5|/(ρgA_wp L)", "xi3": "|ξ3|/A", "xi5": "|ξ5|/(k0 A)"}
    fig, axes = plt.subplots(4, 4, figsize=(16, 13))
    for ax, (xkey, ykey) in zip(axes.flat, panels):
        for method, data in rows.items():
            colour, line, _ = STYLE[method]
            ax.plot([d[xkey] for d in data], [d[ykey] for d in data], line, color=colour, marker=".")
        ax.set_xlabel("ω√(L/g)" if xkey == "omega_nd" else "λ/L")
        ax.set_ylabel(labels.get(ykey, ykey.replace("_deg", " phase [deg]")))
        ax.grid(alpha=0.3)
    handles = [plt.Line2D([], [], color=c, linestyle=s) for c, s, _ in STYLE.values()]
    fig.legend(handles, [n for _, _, n in STYLE.values()], loc="lower center", ncol=3)
    fig.suptitle(title + "  (coefficients per ρ∇, ρ∇L, ρ∇L² with √(L/g) for damping; head seas)", y=0.995)
    fig.tight_layout(rect=(0, 0.03, 1, 0.97))
    fig.savefig(out, dpi=80)
    plt.close(fig)


def reciprocity_figure(files, out):
    fig, axes = plt.subplots(2, len(files), figsize=(4 * len(files), 7), squeeze=False)
    for col, (name, rows) in enumerate(files):
        for method in ("neumann-kelvin", "double-body"):
            colour, _, label = STYLE[method]
            data = rows[method]
            w = [d["omega_nd"] for d in data]
            for row, (k1, k2) in enumerate((("a35", "a53"), ("b35", "b53"))):
                ax = axes[row][col]
                ax.plot(w, [d[k1] for d in data], "-", color=colour, label=f"{k1}, {label}")
                ax.plot(w, [-d[k2] for d in data], ":", color=colour, label=f"-{k2}")
                ax.set_xlabel("ω√(L/g)")
                ax.set_title(f"{name}: {k1} and -{k2}")
                ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    plt.close(fig)


def heading_figure(rows, out):
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    names = ["|X1|/(ρgA_wp)", "|X2|/(ρgA_wp)", "|X3|/(ρgA_wp)", "|X4|/(ρgA_wp L)", "|X5|/(ρgA_wp L)", "|X6|/(ρgA_wp L)"]
    for k, ax in enumerate(axes.flat):
        for method, data in rows.items():
            colour, line, label = STYLE[method]
            ax.plot([d["heading_deg"] for d in data], [d[f"x{k + 1}"] for d in data], line, color=colour, marker=".", label=label)
        ax.set_xlabel("heading β [deg] (180 = head seas)")
        ax.set_ylabel(names[k])
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Journée III, Fr 0.3, λ/L = 1: exciting forces against heading")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    plt.close(fig)


def main():
    src, dst = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    dst.mkdir(parents=True, exist_ok=True)
    reciprocity = []
    for path in sorted(p for p in src.glob("*_Fr*.csv") if not p.name.startswith("heading")):
        rows = read(path)
        stem = path.stem
        sweep_figure(rows, stem.replace("_Fr", ", Fr "), dst / f"rankine_{stem.replace('.', '')}.png")
        if stem.endswith("Fr0.3"):
            reciprocity.append((stem.split("_")[0], rows))
    heading = src / "heading_journee-III_Fr0.3.csv"
    if heading.exists():
        heading_figure(read(heading), dst / "rankine_heading_journee-III_Fr03.png")
    if reciprocity:
        reciprocity_figure(reciprocity, dst / "rankine_timman_newman.png")


if __name__ == "__main__":
    main()
