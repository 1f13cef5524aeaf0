#!/usr/bin/env bash
# Runs the flat flume (flat_flume.yaml) and the standing wave (standing_wave.yaml) with MPS, CMPS
# and CMPS-HS and compares them with linear theory (plot_waves.py).
# usage: examples/waves/run_all.sh [BUILD_DIR] [OUTPUT_ROOT] [-- extra trimps options]
# Ranks: set TRIMPS_RANKS=N to run each case on N MPI ranks. About 9 min (flume) and 1.1 min
# (tank) per method on one core at l0 = 1 cm.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/waves}
shift $(( $# > 2 ? 2 : $# ))
[[ "${1:-}" == "--" ]] && shift
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "run_all.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
for case in flat_flume standing_wave; do
  for method in MPS CMPS CMPS-HS; do
    echo "=== $case, $method"
    "${launcher[@]}" "$trimps" "$here/$case.yaml" --set "method=$method" --output "$root/$case/$method" "$@"
  done
done
/usr/bin/python3 "$here/plot_waves.py" "$root"
