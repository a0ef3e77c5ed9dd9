#!/usr/bin/env bash
# The real-data area (issue 29; docs/validation.md, "The real-data area"):
# the measured chip seal itself as the centre line of a 200 mm area, its
# neighbours random-phase surrogates correlated with it across by
# exp(-|dy|/l) at the real road's l = 24 mm (the apparent 11.15 mm of the
# nine real transverse profiles, docs/validation.md, "Texture across the
# tread"). For each loss law and each way of mixing (every wavelength, or
# only those below 50 mm): the 2D run of the measured line, the mean 3D run
# over the seeds, their ratio, each seed's ratio, and the first seed's
# texture power by mechanism (W).
#
#   bash docs/studies/real_data_area.sh [TEXROLL] [SEEDS]
set -euo pipefail
bin=${1:-target/release/texroll}
seeds=${2:-1 2 3 4}
profile=www/samples/captif_chipseal_station1.dat
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
json() { python3 -c "import json,sys; d=json.load(sys.stdin); print(d$1)"; }
# The measured line as the 3D runs see it: resampled to 0.5 mm.
"$bin" synth --surrogate-of "$profile" --grid-mm 0.5 --width-mm 10 --line-spacing-mm 10 \
  --lateral-correlation-mm inf --measured-centre-line --out "$dir/line-area.txt" >/dev/null
python3 - "$dir/line-area.txt" "$dir/line.csv" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l[:1] != "#" and l.strip()]
with open(sys.argv[2], "w") as f:
    f.write("x (mm),z (mm)\n")
    f.writelines(f"{i * 0.5},{z}\n" for i, z in enumerate(rows[0]))
PY
echo "| loss laws | mixed across | 2D RRC_texture | 3D RRC_texture (mean) | 3D / 2D | per seed | belt, tread elements, indentation [W] (seed 1, 3D) |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for laws in "" "--indentation-loss-factor 0.2"; do
  # shellcheck disable=SC2086
  two=$(TEXROLL_THREADS=1 "$bin" rrc "$dir/line.csv" $laws --json | json "['rrc_texture']")
  for alike in "" 50; do
    runs=()
    for seed in $seeds; do
      extra=()
      [ -n "$alike" ] && extra=(--alike-above-mm "$alike")
      "$bin" synth --surrogate-of "$profile" --grid-mm 0.5 --width-mm 200 --line-spacing-mm 2 \
        --lateral-correlation-mm 24 --measured-centre-line "${extra[@]}" --seed "$seed" --out "$dir/area.txt" >/dev/null
      # shellcheck disable=SC2086
      TEXROLL_THREADS=1 "$bin" rrc "$dir/area.txt" $laws --json > "$dir/run-$seed.json"
      runs+=("$(json "['rrc_texture']" < "$dir/run-$seed.json")")
    done
    first=${seeds%% *}
    python3 - "${laws:-as the seed}" "${alike:-every wavelength}" "$two" "$dir/run-$first.json" "${runs[@]}" <<'PY'
import json, sys
laws, alike, two = sys.argv[1], sys.argv[2], float(sys.argv[3])
parts = json.load(open(sys.argv[4]))["energy"]["texture_parts"]
runs = [float(v) for v in sys.argv[5:]]
mean = sum(runs) / len(runs)
alike = alike if alike == "every wavelength" else f"below {alike} mm"
print(f"| {laws} | {alike} | {two:.3e} | {mean:.3e} | {mean / two:.2f} | {' '.join(f'{r / two:.2f}' for r in runs)} | "
      f"{parts['belt_w']:.1f}, {parts['tread_elements_w']:.1f}, {parts['indentation_w']:.1f} |")
PY
  done
done
