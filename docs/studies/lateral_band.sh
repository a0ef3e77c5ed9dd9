#!/usr/bin/env bash
# The lateral statistics in the macrotexture band (issue 29; docs/validation.md,
# "The long waves across"): `texroll lateral --cutoff-mm C` takes each transverse
# line's waves longer than C out first (src/texture/lateral.rs). Three tables:
#  1. the nine real CAPTIF transverse profiles, with the long waves in and below
#     100, 50 and 20 mm, and what was taken out (its share of the variance, and
#     the share of that which is one shape common to every line);
#  2. the synthesized categories' areas (0.5 m x 200 mm at 0.5 mm, seed 1) at
#     level and tilted chips, below 50 mm, beside the real road;
#  3. the surrogate areas of the bundled chip seal at a lateral correlation
#     length l (AR(1) across, src/texture/correlated_area.rs), their apparent
#     length with the long waves in and below 50 mm, seeds 1 and 2: which l
#     reads as the real road's band.
# About 15 s.
#
#   bash docs/studies/lateral_band.sh [TEXROLL]
set -euo pipefail
bin=${1:-target/release/texroll}
real=../shared/data/captif_transverse_cpx_demo.csv
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
stats() {
  python3 -c "import json,sys; s=json.load(sys.stdin); w=s.get('long_waves')
cells=[format(s[k], '.3f') for k in ('rms_mm', 'skewness', 'kurtosis', 'correlation_length_mm', 'tops_spread_mm')]
cells.append(format(s['tops_spread_mm'] / s['rms_mm'], '.2f'))
share = lambda k: '—' if w[k] is None else format(w[k], '.2f')
cells += [format(w['variance_share'], '.2f'), share('common_shape_share'), share('kept_common_shape_share')] if w else ['—', '—', '—']
print('| ' + ' | '.join(sys.argv[1:] + cells) + ' |')" "$@"
}
head="| RMS [mm] | skewness | kurtosis | apparent correlation length [mm] | spread of the tops [mm] | spread / RMS | long waves' share of the variance | common to every line | of the waves kept, common to every line |"
echo "| surface | waves kept [mm] $head"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
"$bin" lateral "$real" --json | stats "real CAPTIF surface" "all"
for c in 100 50 20; do
  "$bin" lateral "$real" --json --cutoff-mm "$c" | stats "real CAPTIF surface" "below $c"
done
echo
echo "| surface | tilt SD [deg] $head"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
"$bin" lateral "$real" --json --cutoff-mm 50 | stats "real CAPTIF surface, 9 transverse lines" "—"
for cat in DRESSING ISO TLA DAC SMA DPAC PAC; do
  for sd in 0 26; do
    "$bin" synth --category "$cat" --width-mm 200 --line-spacing-mm 0.5 --length-m 0.5 --spacing-mm 0.5 \
      --seed 1 --chip-tilt-sd-deg "$sd" --out "$dir/area.txt" >/dev/null
    "$bin" lateral "$dir/area.txt" --json --cutoff-mm 50 | stats "$cat" "$sd"
  done
done
echo
echo "| l [mm] | seed | apparent length, all waves [mm] | apparent length below 50 mm [mm] | long waves' share of the variance |"
echo "| --- | --- | --- | --- | --- |"
for l in 1 2 2.5 3 5 10 25; do
  for seed in 1 2; do
    "$bin" synth --surrogate-of www/samples/captif_chipseal_station1.dat --grid-mm 2 --width-mm 200 \
      --line-spacing-mm 0.5 --lateral-correlation-mm "$l" --seed "$seed" --out "$dir/area.txt" >/dev/null
    all=$("$bin" lateral "$dir/area.txt" --json | python3 -c "import json,sys; print(format(json.load(sys.stdin)['correlation_length_mm'], '.2f'))")
    "$bin" lateral "$dir/area.txt" --json --cutoff-mm 50 | python3 -c "import json,sys; s=json.load(sys.stdin)
print('| ' + ' | '.join(sys.argv[1:] + [format(s['correlation_length_mm'], '.2f'), format(s['long_waves']['variance_share'], '.2f')]) + ' |')" "$l" "$seed" "$all"
  done
done
