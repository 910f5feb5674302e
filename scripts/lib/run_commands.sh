# shellcheck shell=bash
# Shared by scripts/discretisation_study.sh and scripts/crack_orientation_noise.sh; source it, do not
# run it.

# run_commands JOBS COMMAND...: runs the commands, JOBS at a time, each with its output discarded
# (each run writes its own log.txt and summary.json), and names every one that failed on stderr.
# Returns 0 either way: the reports mark the runs that are missing.
run_commands() {
  local jobs="$1"
  shift
  [ $# -gt 0 ] || return 0
  printf '%s\n' "$@" | xargs -P "$jobs" -I{} bash -c '{} > /dev/null 2>&1 || echo "failed: {}" >&2' || true
}
