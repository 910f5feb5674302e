# shellcheck shell=bash
# Shared by the study scripts (scripts/reproduce.sh, scripts/ensemble.sh); source it, do not run it.

# study_require_jobs SCRIPT VALUE: exits 2 unless VALUE is a positive integer (--jobs, --mpi).
study_require_jobs() {
  case "$2" in
    ''|*[!0-9]*|0) echo "$1: --jobs and --mpi take a positive integer, got '$2'" >&2; exit 2 ;;
  esac
}

# study_frozen_binary BUILD OUT: copies BUILD/app/rockfrac to OUT/.rockfrac and prints the
# copy's absolute path. The runs of a study take an hour or more, and a sweep starts each run
# from its own executable's path: without the copy, a rebuild during the study would change the
# runs that start after it.
study_frozen_binary() {
  local build="$1" out="$2"
  [ -x "$build/app/rockfrac" ] || { echo "build first: $build/app/rockfrac is missing" >&2; exit 2; }
  mkdir -p "$out"
  cp "$build/app/rockfrac" "$out/.rockfrac"
  echo "$(cd "$out" && pwd)/.rockfrac"
}
