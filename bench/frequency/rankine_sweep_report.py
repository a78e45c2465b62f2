#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: The seakeep authors
"""Ratios and scaling exponents of bench_rankine_sweep's JSON output (docs/validation.md).

usage: rankine_sweep_report.py rankine.json
"""
import json
import math
import sys


def main() -> None:
    runs = json.load(open(sys.argv[1]))["benchmarks"]
    sweeps = sorted((r for r in runs if r["name"].startswith("BM_RankineSweep20")), key=lambda r: r["unknowns"])
    lu = {int(r["unknowns"]): r["real_time"] for r in runs if r["name"].startswith("BM_ComplexLu")}
    print("| N per parity | sweep s | build s | assembly s | factorization s | solves s | forces s |")
    print("|---|---|---|---|---|---|---|")
    for r in sweeps:
        print(f"| {int(r['unknowns'])} | {r['real_time']:.1f} | {r['build_s']:.2f} | {r['assembly_s']:.2f} | "
              f"{r['factorization_s']:.1f} | {r['solves_s']:.2f} | {r['forces_s']:.2f} |")
    big = sweeps[-1]
    n = int(big["unknowns"])
    if n in lu and 2 * n in lu:
        t1, t2 = lu[n], lu[2 * n]
        print(f"\nLU (zgetrf) of N = {n}: {t1:.2f} s; of 2N = {2 * n}: {t2:.2f} s (ratio {t2 / t1:.1f}, 8 for N^3)")
        print(f"sweep / (20 LU of 2N, the whole-domain matrix) = {big['real_time'] / (20 * t2):.3f}")
        print(f"sweep / (40 LU of N, the factorizations the sweep does) = {big['real_time'] / (40 * t1):.3f}")
        print(f"sweep / (20 LU of N) = {big['real_time'] / (20 * t1):.3f}")
    # Over the whole range, and between the two largest sizes (out of cache at both).
    for key in ("build_s", "assembly_s"):
        for a, b in ((sweeps[0], sweeps[-1]), (sweeps[-2], sweeps[-1])):
            alpha = math.log(b[key] / a[key]) / math.log(b["unknowns"] / a["unknowns"])
            print(f"{key[:-2]} exponent (N = {int(a['unknowns'])} to {int(b['unknowns'])}): {alpha:.2f}")


if __name__ == "__main__":
    main()
