#!/usr/bin/env bash
# How the 3D run depends on how alike the texture is across the tread
# (issue 29; docs/validation.md, "Texture across the tread"). Areas 200 mm
# wide, lines 2 mm apart, each line a random-phase surrogate of the bundled
# chip seal (resampled to 0.5 mm) correlated across by exp(-|dy|/l)
# (src/texture/correlated_area.rs); l = inf is the extrusion of one line,
# whose 3D run is its 2D run. For each l: the mean over the seeds of the 3D
# RRC_texture, its ratio to the mean 2D run (l = inf), each seed's ratio, the
# lateral statistics of the first seed's area across (src/texture/lateral.rs:
# apparent correlation length, RMS across, spread of the tops), and the first
# seed's belt loss, the tread elements' and the local indentation's losses
# above the smooth road's (W; the indentation's is zero unless OPTS give it
# a loss law).
#
# With ALIKE_MM, waves longer than it stay alike in every line and only the
# shorter ones are mixed (50: the mega texture and the unevenness alike,
# ISO 13473-1's macrotexture mixed). OPTS go to every run, e.g.
# "--indentation-loss-factor 0.2".
#
#   bash docs/studies/lateral_correlation.sh [TEXROLL] [SEEDS] [ALIKE_MM] [OPTS]
set -euo pipefail
bin=${1:-target/release/texroll}
seeds=${2:-1 2 3 4}
alike=()
[ -n "${3:-}" ] && alike=(--alike-above-mm "$3")
read -r -a opts <<<"${4:-}"
profile=www/samples/captif_chipseal_station1.dat
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
json() { python3 -c "import json,sys; print(json.load(sys.stdin)$1)"; }
echo "l_mm mean_rrc_texture_3d ratio_to_2d per_seed apparent_l_mm rms_across_mm tops_spread_mm belt_w tread_w indentation_w"
for l in inf 50 25 20 10 5 2; do
  runs=()
  for seed in $seeds; do
    "$bin" synth --surrogate-of "$profile" --grid-mm 0.5 --width-mm 200 --line-spacing-mm 2 \
      --lateral-correlation-mm "$l" "${alike[@]}" --seed "$seed" --out "$dir/area-$seed.txt"
    TEXROLL_THREADS=1 "$bin" rrc "$dir/area-$seed.txt" "${opts[@]}" --json > "$dir/run-$seed.json"
    runs+=("$(json "['rrc_texture']" < "$dir/run-$seed.json")")
  done
  first=${seeds%% *}
  stats=$("$bin" lateral "$dir/area-$first.txt" --json 2>/dev/null || echo '{}')
  [ "$l" = inf ] && two_d=("${runs[@]}")
  python3 - "$l" "$stats" "$dir/run-$first.json" "${#runs[@]}" "${runs[@]}" "${two_d[@]}" <<'PY'
import json, sys
l, stats, n = sys.argv[1], json.loads(sys.argv[2]), int(sys.argv[4])
energy = json.load(open(sys.argv[3]))["energy"]
runs = [float(v) for v in sys.argv[5:5 + n]]
two_d = [float(v) for v in sys.argv[5 + n:]]
mean = sum(runs) / n
ratio = mean / (sum(two_d) / len(two_d))
fmt = lambda v: "-" if v is None else f"{v:.2f}"
print(l, f"{mean:.3e}", f"{ratio:.3f}", " ".join(f"{r / d:.2f}" for r, d in zip(runs, two_d)),
      fmt(stats.get("correlation_length_mm")), fmt(stats.get("rms_mm")), fmt(stats.get("tops_spread_mm")),
      f"{energy['belt_damping_w']:.1f}", f"{energy['tread_damping_w'] - energy['tread_smooth_road_w']:.2f}",
      f"{energy['indentation_damping_w'] - energy['indentation_smooth_road_w']:.1f}")
PY
done
