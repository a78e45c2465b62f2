#!/usr/bin/env bash
# The compressed Rankine path's cost against N (issue 9): Journee III, Fr 0.3, omega' 3, head
# seas, hull 40 x 10, free surface refined from 42 to 140 panels per length (N = 5 000 ... 50 000),
# each size in its own process (its own peak memory); the smallest also on the dense LU path.
# Prints the table of bench/results/compressed_scaling.txt and the fitted exponent.
# Usage: bench/frequency/compressed_scaling.sh [BUILD_DIR] (default build/release)
set -euo pipefail
build=${1:-build/release}
exe="$build/bench/compressed_solver_scaling_sweeps"
echo "# $(date -u +%F) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
"$exe" --fs-ppl 42 --hull 40x10 --dense
for ppl in 60 85 110 140; do "$exe" --fs-ppl "$ppl" --hull 40x10; done
