#!/usr/bin/env bash
# Resolution study of the Martin & Moyce (1952) dam break: MPS, CMPS, CMPS-HS and enhanced at l0 = a/10,
# a/20 and a/40, one surge-front plot per method against the measured front, and one table of the
# deviation from the data by spacing and method (printed, and written as CSV).
# usage: examples/dam_break/resolution_study.sh [BUILD_DIR] [OUTPUT_ROOT] [-- extra trimps options]
# Ranks: set TRIMPS_RANKS=N to run each case on N MPI ranks.
# Writes OUTPUT_ROOT/<method>/a<N>/ (N = a/l0), OUTPUT_ROOT/surge_front_<method>.png and .csv,
# OUTPUT_ROOT/deviation_<method>.csv and the merged OUTPUT_ROOT/deviation_table.csv.
# About 1.5 minutes on one core (a/40: about 25 s per method, a/20: 4 s, a/10: 1 s).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/dam_break_resolution}
shift $(( $# > 2 ? 2 : $# ))
[[ "${1:-}" == "--" ]] && shift
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "resolution_study.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
a=0.05715
# Every length of martin_moyce.yaml is a multiple of a/40, so only the spacing has to change. The
# step cap (5e-4 s at a/20) scales with l0, so that dt/l0 stays the same on the refinement path
# and every spacing runs under the Courant limit once the column moves.
stats=()
for method in MPS CMPS CMPS-HS enhanced; do
  runs=()
  for n in 10 20 40; do
    spacing=$(/usr/bin/python3 -c "print(repr($a / $n))")
    dt=$(/usr/bin/python3 -c "print(repr(5.0e-4 * 20 / $n))")
    echo "=== $method, l0 = a/$n = $spacing m, dt cap $dt s"
    start=$SECONDS
    "${launcher[@]}" "$trimps" "$here/martin_moyce.yaml" --set "method=$method" --set "particles/spacing=$spacing" \
      --set "time/dt=$dt" --output "$root/$method/a$n" --overwrite --quiet "$@"
    echo "$method a/$n: $((SECONDS - start)) s wall"
    runs+=("$root/$method/a$n")
  done
  /usr/bin/python3 "$here/plot_front.py" "${runs[@]}" --a "$a" --x-wall 0 \
    --png "$root/surge_front_$method.png" --csv "$root/surge_front_$method.csv" --stats "$root/deviation_$method.csv" \
    --title "Dam break (Martin & Moyce 1952, n² = 2), $method: surge front at three spacings"
  stats+=("$root/deviation_$method.csv")
done
/usr/bin/python3 "$here/deviation_table.py" "${stats[@]}" --csv "$root/deviation_table.csv"
