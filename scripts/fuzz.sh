#!/usr/bin/env bash
# Fuzz every input reader of rockfrac (tests/fuzz/README.md, docs/reliability.md) with the
# rockfrac_fuzz driver of BUILD_DIR, a build made with -DROCKFRAC_SANITIZE=ON so that memory
# errors and undefined behaviour are reports, not silent corruption.
#
#   bash scripts/fuzz.sh BUILD_DIR --cases N       # N mutated cases per target
#   bash scripts/fuzz.sh BUILD_DIR --seconds S     # S seconds per target
#   [--seed K] [--jobs J]                          # seed of the mutator (1); targets at once (nproc)
#
# CI runs `--cases 20000` (5 targets: 1e5 cases); the documented long run is `--cases 200000`.
# Findings (inputs that crashed, hung, passed 2 GiB or broke an invariant) are written to
# BUILD_DIR/fuzz-artifacts/<target>/; the script exits 1 when there is any.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:?usage: scripts/fuzz.sh BUILD_DIR --cases N | --seconds S [--seed K] [--jobs J]}"
shift
budget=() seed=1 jobs="$(nproc)"
while [ $# -gt 0 ]; do
  case "$1" in
    --cases|--seconds) budget=("$1" "$2"); shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "scripts/fuzz.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ ${#budget[@]} -eq 2 ] || { echo "scripts/fuzz.sh: give --cases N or --seconds S" >&2; exit 2; }
fuzz="$build/tests/fuzz/rockfrac_fuzz"
[ -x "$fuzz" ] || cmake --build "$build" -j"$(nproc)" --target rockfrac_fuzz

export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1}" UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
logs="$build/fuzz-logs"
mkdir -p "$logs"
fuzz_one() {  # target: the corpus and regressions of tests/fuzz, the dictionary for its kind
  local target="$1" dict=tests/fuzz/dict/toml.txt corpus=()
  case "$target" in checkpoint|png) dict=tests/fuzz/dict/binary.txt ;; esac
  for d in tests/fuzz/corpus/"$target" tests/fuzz/regressions/"$target"; do
    [ -d "$d" ] && corpus+=(--corpus "$d")
  done
  [ "$target" = png ] && corpus+=(--corpus tests/golden)
  "$fuzz" "$target" "${corpus[@]}" --dict "$dict" "${budget[@]}" --seed "$seed" \
    --artifacts "$build/fuzz-artifacts/$target" >"$logs/$target.out" 2>"$logs/$target.err" &&
    echo 0 >"$logs/$target.rc" || echo $? >"$logs/$target.rc"
}

targets=(scenario sweep override checkpoint png)
status=0 running=0
for t in "${targets[@]}"; do
  rm -f "$logs/$t.rc"
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait
for t in "${targets[@]}"; do
  cat "$logs/$t.out"
  [ "$(cat "$logs/$t.rc" 2>/dev/null)" = 0 ] || { status=1; echo "--- $t: exit $(cat "$logs/$t.rc" 2>/dev/null)"; }
  if grep -q -E "FINDING|HANG|OUT OF MEMORY|ERROR: AddressSanitizer|runtime error|the input of this case" "$logs/$t.err"; then
    status=1
    echo "--- $t: findings (full log $logs/$t.err)"
    grep -E -A3 "FINDING|HANG|OUT OF MEMORY|ERROR: AddressSanitizer|runtime error|the input of this case" "$logs/$t.err" | head -40
  fi
done
[ "$status" -eq 0 ] && echo "scripts/fuzz.sh: every target clean" || echo "scripts/fuzz.sh: FINDINGS, see $build/fuzz-artifacts"
exit "$status"
