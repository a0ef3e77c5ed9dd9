#!/usr/bin/env bash
# The real-data area (issue 29; docs/validation.md, "The real-data area"):
# the measured chip seal itself as the centre line of a 200 mm area, its
# neighbours random-phase surrogates correlated with it across by
# exp(-|dy|/l), by default at l = 2.5 mm: the length whose macrotexture
# band (waves below 50 mm across) reads as the nine real transverse
# profiles' 1.53 mm (`texroll lateral --cutoff-mm 50`; docs/validation.md,
# "The long waves across"). l = 24 mm reads as their apparent 11.15 mm with
# the long waves in, the earlier choice. For each loss law and each way of mixing (every
# wavelength, or only those below 50 mm): the 2D run of the measured line,
# the mean 2D run of the surrogates the neighbours are made of (seeds as
# the areas'), the mean 3D run over the seeds, the 3D run over each 2D, and
# the texture power by mechanism (W) of the measured line's 2D run and of
# the first seed's 3D run.
#
#   bash docs/studies/real_data_area.sh [TEXROLL] [SEEDS] [L_MM]
set -euo pipefail
bin=${1:-target/release/texroll}
seeds=(${2:-1 2 3 4})
ell_mm=${3:-2.5}
profile=www/samples/captif_chipseal_station1.dat
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
json() { python3 -c "import json,sys; d=json.load(sys.stdin); print(d$1)"; }
parts() { json "['energy']['texture_parts']" | python3 -c "import ast,sys; p=ast.literal_eval(sys.stdin.read()); print(f\"{p['belt_w']:.1f}, {p['tread_elements_w']:.1f}, {p['indentation_w']:.1f}\")"; }
# The measured line as the 3D runs see it, resampled to 0.5 mm: the centre
# row of a two-line area at l = inf.
"$bin" synth --surrogate-of "$profile" --grid-mm 0.5 --width-mm 10 --line-spacing-mm 10 \
  --lateral-correlation-mm inf --measured-centre-line --out "$dir/line-area.txt" >/dev/null
python3 - "$dir/line-area.txt" "$dir/line.csv" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1]) if l[:1] != "#" and l.strip()]
with open(sys.argv[2], "w") as f:
    f.write("x (mm),z (mm)\n")
    f.writelines(f"{i * 0.5},{z}\n" for i, z in enumerate(rows[len(rows) // 2]))
PY
echo "| loss laws | mixed across | 2D, the measured line | 2D, its surrogates (mean) | 3D (mean) | 3D / measured 2D | 3D / surrogates' 2D | belt, tread elements, indentation [W]: measured 2D; 3D seed ${seeds[0]} |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for entry in "|the seed's" "--indentation-loss-factor 0.2|indentation η = 0.2"; do
  laws=${entry%%|*}
  label=${entry#*|}
  # shellcheck disable=SC2086
  TEXROLL_THREADS=1 "$bin" rrc "$dir/line.csv" $laws --json > "$dir/line.json"
  two=$(json "['rrc_texture']" < "$dir/line.json")
  two_parts=$(parts < "$dir/line.json")
  surrogates=()
  for seed in "${seeds[@]}"; do
    "$bin" synth --surrogate-of "$profile" --grid-mm 0.5 --seed "$seed" --out "$dir/surrogate.csv" >/dev/null
    # shellcheck disable=SC2086
    surrogates+=("$(TEXROLL_THREADS=1 "$bin" rrc "$dir/surrogate.csv" $laws --json | json "['rrc_texture']")")
  done
  for alike in "" 50; do
    runs=()
    for seed in "${seeds[@]}"; do
      extra=()
      [ -n "$alike" ] && extra=(--alike-above-mm "$alike")
      "$bin" synth --surrogate-of "$profile" --grid-mm 0.5 --width-mm 200 --line-spacing-mm 2 \
        --lateral-correlation-mm "$ell_mm" --measured-centre-line "${extra[@]}" --seed "$seed" --out "$dir/area.txt" >/dev/null
      # shellcheck disable=SC2086
      TEXROLL_THREADS=1 "$bin" rrc "$dir/area.txt" $laws --json > "$dir/run-$seed.json"
      runs+=("$(json "['rrc_texture']" < "$dir/run-$seed.json")")
    done
    three_parts=$(parts < "$dir/run-${seeds[0]}.json")
    python3 - "$label" "${alike:-every wavelength}" "$two" "$two_parts" "$three_parts" "${#runs[@]}" "${runs[@]}" "${surrogates[@]}" <<'PY'
import sys
label, alike, two, two_parts, three_parts, n = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4], sys.argv[5], int(sys.argv[6])
runs = [float(v) for v in sys.argv[7:7 + n]]
sur = [float(v) for v in sys.argv[7 + n:]]
mean, smean = sum(runs) / n, sum(sur) / len(sur)
alike = alike if alike == "every wavelength" else f"below {alike} mm"
print(f"| {label} | {alike} | {two:.3e} | {smean:.3e} | {mean:.3e} | {mean / two:.2f} | {mean / smean:.2f} | {two_parts}; {three_parts} |")
PY
  done
done
