#!/usr/bin/env bash
# Time per metre of road: a long road rolled along once against a 2.8 m
# profile repeated, the same binary, alternating, in one run:
#   scripts/time-per-metre.sh [BIN] [REPEATS]
# Synthesizes SMA 0/11 at 1 mm: 2.8 m (repeated), and 20 m and 100 m with
# ISO 8608 class B unevenness (rolled along once), runs `texroll rrc FILE
# --json` on each REPEATS times (default 3) in turn, and prints the median
# wall time (the run's own wall_time_s), the time per metre of road and its
# ratio to the 2.8 m run's.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-target/ci/texroll}
REPEATS=${2:-3}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
"$BIN" synth --category SMA --seed 1 --length-m 2.8 --spacing-mm 1 --out "$WORK/sma_2.8.csv"
"$BIN" synth --category SMA --seed 1 --length-m 20 --spacing-mm 1 --unevenness-class B --out "$WORK/sma_20.csv"
"$BIN" synth --category SMA --seed 1 --length-m 100 --spacing-mm 1 --unevenness-class B --out "$WORK/sma_100.csv"
for _ in $(seq "$REPEATS"); do
  for L in 2.8 20 100; do
    "$BIN" rrc "$WORK/sma_$L.csv" --json | python3 -c "import json,sys; d=json.load(sys.stdin); print($L, d['wall_time_s'], d['revolutions'], len(d['segments']), d['converged'])" >>"$WORK/times"
  done
done
python3 - "$WORK/times" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
by = {}
for L, t, revs, segs, conv in rows:
    by.setdefault(float(L), []).append((float(t), float(revs), int(segs), conv))
base = statistics.median(t for t, *_ in by[2.8]) / 2.8
print("| road | median wall time [s] | revolutions | segments | converged | s per m | per m / 2.8 m's |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for L, runs in sorted(by.items()):
    t = statistics.median(r[0] for r in runs)
    print(f"| {L:g} m | {t:.2f} | {runs[0][1]:.2f} | {runs[0][2]} | {runs[0][3]} | {t / L:.3f} | {t / L / base:.2f} |")
PY
