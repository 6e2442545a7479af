#!/usr/bin/env bash
# `make test-export`: the exports of every walker scenario in scenarios/paper/ checked by the
# tools that will read them.
#   - Blender (Debian's 3.4, headless) imports each BVH and each .glb with its stock importers;
#     world positions of hips, knees, toes and hands match the simulation within 0.25 mm at
#     every frame (blender_fk.py).
#   - The Khronos glTF validator (npm gltf-validator) reports zero errors and zero warnings for
#     each .glb (validate.mjs).
# Besides the default export (30 fps, world-space root motion, metres) three variants are
# checked: 120 fps in place in centimetres, 24 fps, and 60 fps in place.
#
# Usage: tests/export/run.sh [--append-to LOG]
# With --append-to, a line "test result: ok. N passed; F failed; ..." (cargo's format) is
# appended to LOG, so `make test` counts these checks in its total. Exit 0 only if all pass.
set -euo pipefail
cd "$(dirname "$0")/../.."

LOG=""
if [ "${1:-}" = "--append-to" ]; then LOG="$2"; fi
PASS=0
FAIL=0
DONE=0
START=$(date +%s)
finish() {
  # Anything that ended the script early counts as a failure.
  if [ "$DONE" != 1 ]; then FAIL=$((FAIL + 1)); echo "test-export: stopped early (see above)"; fi
  local secs=$(( $(date +%s) - START ))
  local status=ok; [ "$FAIL" = 0 ] || status=FAILED
  echo "test-export: $PASS passed, $FAIL failed in ${secs}s"
  if [ -n "$LOG" ]; then
    echo "test result: $status. $PASS passed; $FAIL failed; 0 ignored; 0 measured; 0 filtered out; finished in ${secs}s (test-export: Blender imports, glTF validator)" >> "$LOG"
  fi
}
trap finish EXIT

command -v blender >/dev/null || { echo "test-export: blender not found (apt-get install blender python3-numpy)"; exit 1; }
command -v node >/dev/null || { echo "test-export: node not found"; exit 1; }
if [ ! -d tests/export/node_modules/gltf-validator ]; then
  (cd tests/export && npm ci --no-audit --no-fund --loglevel=error)
fi
cargo build -q -p cpgwalk-cli
BIN=target/debug/cpgwalk
OUT=target/export-test
rm -rf "$OUT"
mkdir -p "$OUT"

# run NAME SCENARIO OUTDIR [options...]: the exports of one run.
cases=()
glbs=()
add_cases() { # name reference.csv fps scale in_place bvh glb
  cases+=("{\"name\": \"$1\", \"kind\": \"bvh\", \"file\": \"$PWD/$6\", \"csv\": \"$PWD/$2\", \"fps\": $3, \"scale\": $4, \"in_place\": $5}")
  cases+=("{\"name\": \"$1\", \"kind\": \"glb\", \"file\": \"$PWD/$7\", \"csv\": \"$PWD/$2\", \"fps\": $3, \"scale\": $4, \"in_place\": $5}")
  glbs+=("$7")
}

for s in scenarios/paper/*.toml; do
  grep -qx '\[walker\]' "$s" || continue
  n=$(basename "$s" .toml)
  d="$OUT/$n"
  "$BIN" run "$s" --out "$d" --quiet --bvh "$d/walk.bvh" --glb "$d/walk.glb" --gif "$d/walk.gif"
  # The reference: the same scenario sampled at every step (sample_rate = 1/dt).
  dt=$(awk -F= '/^dt[ \t]*=/ { sub(/#.*/, "", $2); gsub(/[ \t]/, "", $2); print $2; exit }' "$s")
  rate=$(awk -v dt="${dt:-0.001}" 'BEGIN { printf "%d", 1 / dt + 0.5 }')
  { echo "sample_rate = $rate"; grep -v '^sample_rate' "$s"; } > "$d/full_rate.toml"
  "$BIN" run "$d/full_rate.toml" --out "$d/full_rate" --quiet
  ref="$d/full_rate/trajectory.csv"
  add_cases "$n" "$ref" 30 1 false "$d/walk.bvh" "$d/walk.glb"
  case "$n" in
    fig08_flat_arms) v="--fps 120 --in-place --scale 100"; fps=120; scale=100; inplace=true ;;
    fig13_uneven) v="--fps 24"; fps=24; scale=1; inplace=false ;;
    fig11_slope_c15) v="--fps 60 --in-place"; fps=60; scale=1; inplace=true ;;
    *) continue ;;
  esac
  # shellcheck disable=SC2086
  "$BIN" run "$s" --out "$d/variant" --quiet --bvh "$d/variant.bvh" --glb "$d/variant.glb" $v
  add_cases "$n ($v)" "$ref" "$fps" "$scale" "$inplace" "$d/variant.bvh" "$d/variant.glb"
done

{ echo "["; (IFS=,; echo "${cases[*]}"); echo "]"; } > "$OUT/cases.json"

count() { # LOGFILE EXPECTED: adds its ok/FAIL lines to the totals; missing results fail
  local ok bad
  ok=$(grep -c '^ok ' "$1" || true)
  bad=$(grep -c '^FAIL ' "$1" || true)
  PASS=$((PASS + ok))
  FAIL=$((FAIL + bad + ($2 > ok + bad ? $2 - ok - bad : 0)))
}

echo "test-export: Blender imports ${#cases[@]} files"
blender -b --factory-startup --python-exit-code 1 --python tests/export/blender_fk.py -- "$OUT/cases.json" "$OUT/blender.json" > "$OUT/blender.log" 2>&1 || true
grep -E '^(ok|FAIL) ' "$OUT/blender.log" || tail -20 "$OUT/blender.log"
count "$OUT/blender.log" "${#cases[@]}"

echo "test-export: glTF validator on ${#glbs[@]} files"
node tests/export/validate.mjs "${glbs[@]}" > "$OUT/validator.log" 2>&1 || true
cat "$OUT/validator.log"
count "$OUT/validator.log" "${#glbs[@]}"

python3 - "$OUT/blender.json" <<'EOF' || true
import json, sys
r = json.load(open(sys.argv[1]))["cases"]
for kind in ("bvh", "glb"):
    errs = [c["max_error_m"] for c in r if c.get("kind") == kind and "max_error_m" in c]
    if errs:
        print("test-export: Blender %s import: max FK error %.2e m over %d files" % (kind, max(errs), len(errs)))
EOF
DONE=1
[ "$FAIL" = 0 ]
