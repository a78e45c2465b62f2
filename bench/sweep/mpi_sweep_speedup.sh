#!/usr/bin/env bash
# MPI sweep speed-up (issue 9): a 20-frequency Wigley III sweep, `mpirun -n 2` (one thread each)
# against one process on one thread (--threads 1); checks that every output file but run.json is
# byte-identical and reports the speed-up and the machine's load before and after each run.
#   bench/sweep/mpi_sweep_speedup.sh [path/to/seakeep]
# Cases: (1) zero speed (the beach, a grid and solver per frequency, 1-3.5 s a frequency on one
# thread): the sweep issue 9 measures. (2) Fr 0.4 with the shifted collocation, one grid for the
# speed: every process builds that speed's influence blocks once, a serial part that bounds the
# speed-up (reported, not required). Output: stdout (bench/results/mpi_sweep_speedup.txt).
set -euo pipefail
exe=${1:-build/release/apps/seakeep/seakeep}
command -v mpirun >/dev/null || { echo "mpi_sweep_speedup: mpirun not found (scripts/setup installs openmpi-bin)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi_flags=(-n 2 --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi_flags+=(--allow-run-as-root)
lambdas="[0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.5]"

write_case() {  # name froude panels_per_length
  cat > "$work/$1.toml" <<TOML
[hull]
kind = "wigley"
form = "journee-III"

[hull.mesh]
panels_length = 30
panels_girth = 6

[free_surface]
panels_per_length = $3

[run]
method = "rankine"
linearization = "double-body"
froude = [$2]
wavelength_ratio = $lambdas
headings_deg = [180.0]
TOML
}

status=0
measure() {  # name description
  local name=$1
  echo "## $2"
  echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  local t0 t1 t2
  t0=$(date +%s.%N)
  "$exe" run "$work/$name.toml" --output "$work/$name-one" --threads 1 2> "$work/$name-one.log"
  t1=$(date +%s.%N)
  mpirun "${mpi_flags[@]}" "$exe" run "$work/$name.toml" --output "$work/$name-two" 2> "$work/$name-two.log"
  t2=$(date +%s.%N)
  echo "# load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
  grep -m1 "unknowns per parity" "$work/$name-one.log" | sed 's/^seakeep: rankine: /# /'
  grep "rank [01] of 2" "$work/$name-two.log" | sed 's/^seakeep: /# /'
  local one two units same=yes n=0
  one=$(awk "BEGIN { print $t1 - $t0 }")
  two=$(awk "BEGIN { print $t2 - $t1 }")
  units=$(grep -c ": unit " "$work/$name-one.log" || true)
  for f in "$work/$name-one"/*; do
    local base
    base=$(basename "$f")
    if [ "$base" = run.json ] || [ -d "$f" ]; then continue; fi
    n=$((n + 1))
    cmp -s "$f" "$work/$name-two/$base" || { same=no; echo "DIFFERS: $base"; }
  done
  printf 'one process, --threads 1:     %8.2f s (%d work units)\n' "$one" "$units"
  printf 'mpirun -n 2, one thread each: %8.2f s\n' "$two"
  printf 'speed-up:                     %8.2f\n' "$(awk "BEGIN { print $one / $two }")"
  echo "identical output files (all $n but run.json): $same"
  [ "$same" = yes ] || status=1
}

echo "# seakeep MPI sweep speed-up: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "# (issue 9 asks >= 1.8 for a 20-frequency sweep; the load is that of the whole machine, shared)"
write_case zero 0.0 10
measure zero "Wigley III 30 x 6 hull panels, zero speed (beach: a grid per frequency), panels_per_length 10, 20 wavelengths lambda/L 0.5-3.5, head seas"
write_case shifted 0.4 20
measure shifted "Wigley III 30 x 6, Fr 0.4 (shifted collocation: one grid, its influence blocks built once per process), panels_per_length 20, same wavelengths"
exit $status
