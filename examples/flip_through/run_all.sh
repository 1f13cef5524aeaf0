#!/usr/bin/env bash
# Runs the flip-through impact (flip_through.yaml) with MPS, CMPS, CMPS-HS and enhanced, then analyses the
# wall pressure as the CMPS-HS paper's Fig. 6 and the pressure field around the impact (Figs. 3 and 5).
# usage: examples/flip_through/run_all.sh [BUILD_DIR] [OUTPUT_ROOT] [coarse|full] [-- extra trimps options]
#   full (default): the CMPS-HS paper's l0 = 4 mm, the case file as it is.
#   coarse: l0 = 8 mm with the stroke and the fine window calibrated for it (a few minutes per method).
# Ranks: set TRIMPS_RANKS=N to run each method on N MPI ranks.
# Methods: TRIMPS_METHODS="enhanced CMPS-HS" runs fewer.
# Writes OUTPUT_ROOT/{MPS,CMPS,CMPS-HS,enhanced}/ (each summary.json gains an 'impact analysis' section),
# OUTPUT_ROOT/fig6_wall_pressure.{png,csv}, OUTPUT_ROOT/fig5_pressure_fields.png and
# OUTPUT_ROOT/impact.csv (peak, its t~ and the dropout count per method, also printed).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/flip_through}
size=${3:-full}
shift $(( $# > 3 ? 3 : $# ))
[[ "${1:-}" == "--" ]] && shift
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "run_all.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
source "$here/sizes.sh"
case $size in
  full) options=("${full_options[@]}"); window=("${full_window[@]}") ;;
  coarse) options=("${coarse_options[@]}"); window=("${coarse_window[@]}") ;;
  *) echo "run_all.sh: size must be coarse or full, not '$size'" >&2; exit 2 ;;
esac
methods=(${TRIMPS_METHODS:-MPS CMPS CMPS-HS enhanced})
runs=()
for method in "${methods[@]}"; do
  echo "=== $method ($size)"
  start=$SECONDS
  method_options=()
  [[ $method == CMPS ]] && method_options=("${cmps_options[@]}")
  "${launcher[@]}" "$trimps" "$here/flip_through.yaml" --set "method=$method" --output "$root/$method" \
    --overwrite --quiet \
    "${options[@]}" "${method_options[@]}" "$@"
  echo "$method: $((SECONDS - start)) s wall"
  runs+=("$root/$method")
done
/usr/bin/python3 "$here/plot_impact.py" "${runs[@]}" --window "${window[@]}" \
  --png "$root/fig6_wall_pressure.png" --csv "$root/fig6_wall_pressure.csv" --table "$root/impact.csv" \
  --snapshots-png "$root/fig5_pressure_fields.png"
