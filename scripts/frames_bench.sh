#!/usr/bin/env bash
# The frames' share of a job's wall time (docs/performance.md "Frames"): ROUNDS rounds of three
# runs in turn, OLD binary with frames, NEW binary with frames, NEW with --no-render, each under
# /usr/bin/time at nice 10; one line per run appended to OUT/results.tsv: round, kind, load
# average, wall, user and system CPU [s], state hash, and the animations' tail (seconds from the
# final checkpoint.bin to the last animation file). The frames of the first round are kept.
#
#   bash scripts/frames_bench.sh SCENARIO ROUNDS OUT OLD_ROCKFRAC NEW_ROCKFRAC
set -u
scenario=$1; rounds=$2; out=$3; old=$4; new=$5
mkdir -p "$out"; results=$out/results.tsv
[ -f "$results" ] || printf 'round\tkind\tload1\twall\tuser\tsys\thash\ttail\n' > "$results"
for r in $(seq 1 "$rounds"); do
  for kind in old new norender; do
    case $kind in
      old) bin=$old; extra= ;;
      new) bin=$new; extra= ;;
      norender) bin=$new; extra=--no-render ;;
    esac
    dir=$out/run-$r-$kind; rm -rf "$dir"
    load=$(cut -d' ' -f1 /proc/loadavg)
    # $extra unquoted on purpose: empty, or the one option --no-render
    # shellcheck disable=SC2086
    /usr/bin/time -f '%e %U %S' -o "$out/time.txt" nice -n 10 "$bin" run "$scenario" --out "$dir" \
      $extra > "$out/log-$r-$kind.txt" 2>&1
    read -r wall user sys < "$out/time.txt"
    hash=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['state_hash'])" \
      "$dir/summary.json")
    tail=$(python3 - "$dir" <<'PY'
import os, sys
d = sys.argv[1]
end = os.path.getmtime(os.path.join(d, 'checkpoint.bin'))
made = [os.path.getmtime(os.path.join(d, f)) for f in os.listdir(d) if f.startswith('animation')]
print('%.2f' % (max(made) - end) if made else '-')
PY
)
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$r" "$kind" "$load" "$wall" "$user" "$sys" "$hash" \
      "$tail" | tee -a "$results"
    [ "$r" -gt 1 ] && rm -rf "$dir/frames"
  done
done
