#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: The seakeep authors
"""Splits the Neumann-Kelvin deviation from Michell into a grid part and a thickness part.

Reads rows of `thin_ship_convergence` (B/L, Fr, ppl, ..., NK/Mi-1 in the 8th column) from the
files given, or stdin. Thin-ship theory makes R_NK / R_Michell - 1 = e(h) + a(h) B/L + O((B/L)^2):
e(h) is the discretization's error on Michell's own problem (B/L -> 0 on the same grid), a B/L
the Neumann-Kelvin problem's own departure from Michell (the hull's thickness). For each Fr and
grid (hull mesh, extents, density) with three or more beams, prints the least-squares line in B/L (its intercept e and
the thickness part a * 0.02 at B/L = 0.02) and the same two from the quadratic through the
points and from a fit e + c (B/L) ln(B/L), as a check of how much the split depends on the form
of the correction. With --complete, the same for the exact-Bernoulli pressure force (the
full/Mi-1 column, 13th, of the rows that have it; resistance/near_field_resistance.hpp).
Run: python3 bench/resistance/thickness_split.py [--complete] bench/results/thin_ship_convergence.txt
"""
import collections
import fileinput
import re
import sys

import numpy as np

# A grid is named by the headers the bench prints before its rows (hull panels, extents, and the
# waterline refinement r of the free-surface rows at the hull).
complete = "--complete" in sys.argv[1:]
column = 12 if complete else 7
rows = collections.defaultdict(dict)
hull, extents, refinement = "", "", 1.0
for line in fileinput.input([a for a in sys.argv[1:] if a != "--complete"]):
    if line.startswith("# standard Wigley"):
        hull = re.search(r"hull (\d+ x \d+)", line).group(1)
        continue
    if line.startswith("# free surface"):
        extents = ", ".join(re.findall(r"(\d+\.\d+) L", line))
        refined = re.search(r"waterline refinement (\d+\.\d+)", line)
        refinement = float(refined.group(1)) if refined else 1.0
        continue
    parts = line.split()
    if len(parts) <= column or line.lstrip().startswith("#"):
        continue
    try:
        beam, fr, ppl, dev = float(parts[0]), float(parts[1]), float(parts[2]), float(parts[column])
    except ValueError:
        continue
    rows[(hull, extents, refinement, fr, ppl)][beam] = dev  # a later row for the same case replaces an earlier one

print(f"{'hull':>7} {'ahead, behind, aside':>20} {'r':>4} {'Fr':>5} {'ppl':>5} {'B/L values':>20} {'deviations %':>26} {'e line %':>8} {'t line %':>9} {'e quad %':>9} {'t quad %':>9} {'e log %':>8} {'t log %':>8}")
for (hull, extents, refinement, fr, ppl), by_beam in sorted(rows.items()):
    if len(by_beam) < 3:
        continue
    b = np.array(sorted(by_beam))
    d = np.array([by_beam[x] for x in b])
    slope, intercept = np.polyfit(b, d, 1)
    quad = np.polyfit(b, d, 2)
    # the quadratic's intercept and its departure at B/L = 0.02 (the linear term's check)
    quad_thickness = np.polyval(quad, 0.02) - quad[2]
    # a correction c B/L ln(B/L), the form a weak singularity at the stem or the waterline gives
    log_fit, _, _, _ = np.linalg.lstsq(np.column_stack([np.ones_like(b), b * np.log(b)]), d, rcond=None)
    log_thickness = log_fit[1] * 0.02 * np.log(0.02)
    print(f"{hull:>7} {extents:>20} {refinement:4.1f} {fr:5.2f} {ppl:5.0f} {','.join(f'{x:g}' for x in b):>20} "
          f"{' '.join(f'{100 * x:+6.2f}' for x in d):>26} {100 * intercept:+8.2f} {100 * slope * 0.02:+9.2f} "
          f"{100 * quad[2]:+9.2f} {100 * quad_thickness:+9.2f} "
          f"{100 * log_fit[0]:+8.2f} {100 * log_thickness:+8.2f}")
