#!/usr/bin/env bash
# Runs the CMPS-HS paper's hydrostatic tank with MPS, CMPS, CMPS-HS and enhanced and draws Fig. 2.
# usage: examples/hydrostatic/run_all.sh [BUILD_DIR] [OUTPUT_ROOT] [-- extra trimps options]
# Ranks: set TRIMPS_RANKS=N to run each method on N MPI ranks.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/hydrostatic}
shift $(( $# > 2 ? 2 : $# ))
[[ "${1:-}" == "--" ]] && shift
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "run_all.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
for method in MPS CMPS CMPS-HS enhanced; do
  echo "=== $method"
  "${launcher[@]}" "$trimps" "$here/hydrostatic.yaml" --set "method=$method" --output "$root/$method" --overwrite "$@"
done
/usr/bin/python3 "$here/plot_fig2.py" "$root"
