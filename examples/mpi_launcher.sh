# Sourced by the examples' run scripts: sets the array `launcher` to run trimps on TRIMPS_RANKS MPI
# ranks when that is set (empty: one rank, no mpirun). Root needs --allow-run-as-root; more ranks
# than cores need --oversubscribe.
launcher=()
if [[ -n "${TRIMPS_RANKS:-}" ]]; then
  launcher=(mpirun --oversubscribe -np "$TRIMPS_RANKS")
  [[ $(id -u) -eq 0 ]] && launcher+=(--allow-run-as-root)
fi
