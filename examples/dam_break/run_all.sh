#!/usr/bin/env bash
# Runs the Martin & Moyce (1952) dam break with MPS, CMPS and CMPS-HS at the case's spacing
# (l0 = a/20), then plots the surge front of all three against the measured front and prints each
# method's deviation from it over T <= 3.
# usage: examples/dam_break/run_all.sh [BUILD_DIR] [OUTPUT_ROOT] [-- extra trimps options]
# Ranks: set TRIMPS_RANKS=N to run each method on N MPI ranks.
# Writes OUTPUT_ROOT/{MPS,CMPS,CMPS-HS}/, OUTPUT_ROOT/surge_front.png, surge_front.csv (the
# dimensionless histories) and deviation.csv (the per-method statistics).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/dam_break}
shift $(( $# > 2 ? 2 : $# ))
[[ "${1:-}" == "--" ]] && shift
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "run_all.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
for method in MPS CMPS CMPS-HS enhanced; do
  echo "=== $method"
  start=$SECONDS
  "${launcher[@]}" "$trimps" "$here/martin_moyce.yaml" --set "method=$method" --output "$root/$method" \
    --overwrite --quiet "$@"
  echo "$method: $((SECONDS - start)) s wall"
done
# a and the wall position are the case file's: column width 0.05715 m against x min = 0.
/usr/bin/python3 "$here/plot_front.py" "$root/MPS" "$root/CMPS" "$root/CMPS-HS" --a 0.05715 --x-wall 0 \
  --png "$root/surge_front.png" --csv "$root/surge_front.csv" --stats "$root/deviation.csv" \
  --title "Dam break (Martin & Moyce 1952, n² = 2), l0 = a/20: surge front"
