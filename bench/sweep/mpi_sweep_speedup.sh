#!/usr/bin/env bash
# MPI sweep speed-up (issue 9): a 20-frequency Wigley III sweep (Fr 0.4, head seas, shifted
# collocation, about 1-3 s a frequency on one thread) with `mpirun -n 2` (one thread each) against
# one process on one thread (--threads 1); checks that every output file but run.json is
# byte-identical and reports the speed-up and the machine's load before and after.
#   bench/sweep/mpi_sweep_speedup.sh [path/to/seakeep] [panels_per_length]
# Output: stdout (bench/results/mpi_sweep_speedup.txt holds a stored run).
set -euo pipefail
exe=${1:-build/release/apps/seakeep/seakeep}
ppl=${2:-20}
command -v mpirun >/dev/null || { echo "mpi_sweep_speedup: mpirun not found (scripts/setup installs openmpi-bin)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/sweep20.toml" <<TOML
[hull]
kind = "wigley"
form = "journee-III"

[hull.mesh]
panels_length = 30
panels_girth = 6

[free_surface]
panels_per_length = $ppl

[run]
method = "rankine"
linearization = "double-body"
froude = [0.4]
wavelength_ratio = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.5]
headings_deg = [180.0]
TOML
mpi_flags=(-n 2 --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi_flags+=(--allow-run-as-root)

echo "# seakeep MPI sweep speed-up: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "# case: Wigley III 30 x 6 hull panels, free_surface.panels_per_length = $ppl, Fr 0.4, 20 wavelengths, head seas"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(date +%s.%N)
"$exe" run "$work/sweep20.toml" --output "$work/one" --threads 1 2> "$work/one.log"
t1=$(date +%s.%N)
mpirun "${mpi_flags[@]}" "$exe" run "$work/sweep20.toml" --output "$work/two" 2> "$work/two.log"
t2=$(date +%s.%N)
echo "# load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
grep -m1 "unknowns per parity" "$work/one.log" | sed 's/^/# /'
one=$(awk "BEGIN { print $t1 - $t0 }")
two=$(awk "BEGIN { print $t2 - $t1 }")
units=$(grep -c ": unit " "$work/one.log" || true)
same=yes
n=0
for f in "$work/one"/*; do
  name=$(basename "$f")
  [ "$name" = run.json ] || [ -d "$f" ] && continue
  n=$((n + 1))
  cmp -s "$f" "$work/two/$name" || { same=no; echo "DIFFERS: $name"; }
done
printf 'one process, --threads 1:     %8.2f s (%d work units)\n' "$one" "$units"
printf 'mpirun -n 2, one thread each: %8.2f s\n' "$two"
printf 'speed-up:                     %8.2f (issue 9 asks >= 1.8)\n' "$(awk "BEGIN { print $one / $two }")"
echo "identical output files (all $n but run.json): $same"
[ "$same" = yes ]
