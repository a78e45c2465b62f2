#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: The seakeep authors
"""RMS difference between strip theory and the 3-D double-body solver over omega' = 2-7, relative
to the 3-D RMS value, from wigley_sweeps' CSVs (the table of docs/validation.md, "Sweeps").

usage: strip_against_rankine_table.py CSV_DIR
"""
import csv, sys, math, glob, os
d = sys.argv[1]
order = ['journee-III','journee-II','journee-IV','journee-I','modified']
cols = ['a33','b33','a55','b55','a35','b35','a53','b53']
for h in order:
    for fr in ['0.2','0.3']:
        rows = [r for r in csv.reader(l for l in open(os.path.join(d, f'{h}_Fr{fr}.csv')) if not l.startswith('#'))]
        head = rows[0]; data = rows[1:]
        idx = {c: head.index(c) for c in cols}; w = head.index('omega_nd'); m = head.index('method')
        strip = {float(r[w]): r for r in data if r[m] == 'strip'}
        db = {float(r[w]): r for r in data if r[m] == 'double-body'}
        out = []
        for c in cols:
            num = den = 0.0
            for om, r in db.items():
                if om < 2 - 1e-9 or om > 7 + 1e-9 or om not in strip: continue
                a = float(r[idx[c]]); b = float(strip[om][idx[c]])
                num += (a - b) ** 2; den += a ** 2
            out.append(f"{round(100 * math.sqrt(num / den))} %")
        print(f"| {h} | {fr} | " + " | ".join(out) + " |")
