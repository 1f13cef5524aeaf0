#!/usr/bin/env bash
# Runs the Buchner dam break (buchner.yaml) with MPS, CMPS, CMPS-HS and enhanced at the spacings
# given (default H/40 and H/80), then plots P1 and P2 against the experiment and writes the table of
# docs/dam_break.md (rise, plateau mean and noise, second peak, negative samples).
# usage: examples/dam_break/wall_pressure_study.sh [BUILD_DIR] [OUTPUT_ROOT] [H/l0 ...] [-- trimps options]
#   H/l0 from 20, 40, 80, 160 (each needs the tank's 5.366 H on whole spacings: the case file's x max
#   is replaced by the nearest length, listed below). Methods: TRIMPS_METHODS="enhanced CMPS-HS" to run
#   fewer. Ranks: TRIMPS_RANKS=N. H/80 takes about 10 minutes a method on 2 ranks, H/160 about an hour.
#   Options after -- go to every run, e.g. -- --set scheme/stabilizer=collision (docs/dam_break.md).
# Writes OUTPUT_ROOT/H<N>/<method>/, OUTPUT_ROOT/wall_pressure.png and wall_pressure.csv.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
root=${2:-output/dam_break/buchner}
shift $(( $# > 2 ? 2 : $# ))
resolutions=()
while [[ $# -gt 0 && $1 != "--" ]]; do resolutions+=("$1"); shift; done
[[ "${1:-}" == "--" ]] && shift
extra=("$@")
[[ ${#resolutions[@]} -gt 0 ]] || resolutions=(40 80)
methods=(${TRIMPS_METHODS:-MPS CMPS CMPS-HS enhanced})
trimps=$build/src/trimps
[[ -x $trimps ]] || { echo "wall_pressure_study.sh: no trimps at $trimps (build first: cmake --build $build)" >&2; exit 2; }
source "$here/../mpi_launcher.sh"
runs=()
for n in "${resolutions[@]}"; do
  # spacing and the tank's right wall (5.366 H = 3.22 m to the nearest whole number of spacings)
  case $n in
    20) spacing=0.03; wall=3.21 ;;
    40) spacing=0.015; wall=3.225 ;;
    80) spacing=0.0075; wall=3.2175 ;;
    160) spacing=0.00375; wall=3.22125 ;;
    *) echo "wall_pressure_study.sh: H/l0 must be 20, 40, 80 or 160, not '$n'" >&2; exit 2 ;;
  esac
  for method in "${methods[@]}"; do
    echo "=== $method, H/$n"
    start=$SECONDS
    "${launcher[@]}" "$trimps" "$here/buchner.yaml" --set "method=$method" --output "$root/H$n/$method" \
      --overwrite --quiet \
      --set "particles/spacing=$spacing" --set "geometry/tank/x max=$wall" \
      --set "pressure sensors/P1/x=$wall" --set "pressure sensors/P2/x=$wall" \
      --set "pressure sensors/P1/radius=$spacing" --set "pressure sensors/P2/radius=$spacing" "${extra[@]}"
    echo "$method, H/$n: $((SECONDS - start)) s wall"
    runs+=("$root/H$n/$method")
  done
done
/usr/bin/python3 "$here/plot_wall_pressure.py" "${runs[@]}" --png "$root/wall_pressure.png" --table "$root/wall_pressure.csv"
