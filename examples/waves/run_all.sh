#!/usr/bin/env bash
# Runs the wave cases with MPS, CMPS, CMPS-HS and enhanced and compares them with linear theory
# (plot_waves.py): the standing wave (standing_wave.yaml, a/l0 = 5), the flume with waves resolved by
# ten particles per height (flat_flume_resolved.yaml) and the first-order flume (flat_flume.yaml).
# usage: examples/waves/run_all.sh [BUILD_DIR] [OUTPUT_ROOT] [CASE ...] [-- extra trimps options]
# CASE: any of standing_wave flat_flume_resolved flat_flume (default: all three).
# Ranks: set TRIMPS_RANKS=N to run each case on N MPI ranks. Measured per method: standing wave 2.5 min
# on one rank; resolved flume 20-25 min on two ranks; first-order flume 4 min on two.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/waves}
shift $(( $# > 2 ? 2 : $# ))
cases=()
while [[ $# -gt 0 && "$1" != "--" ]]; do cases+=("$1"); shift; done
[[ "${1:-}" == "--" ]] && shift
[[ ${#cases[@]} -eq 0 ]] && cases=(standing_wave flat_flume_resolved flat_flume)
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "run_all.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
for case in "${cases[@]}"; do
  for method in MPS CMPS CMPS-HS enhanced; do
    echo "=== $case, $method"
    "${launcher[@]}" "$trimps" "$here/$case.yaml" --set "method=$method" --output "$root/$case/$method" \
      --overwrite --quiet "$@"
  done
done
/usr/bin/python3 "$here/plot_waves.py" "$root"
