#!/usr/bin/env bash
# `make test-wheel`: the wheel in target/wheels/ (make wheel) installs and runs without Rust.
#   - a fresh venv (target/wheel-test-venv, removed first) with PATH reduced to the system's
#     /usr/bin:/bin, so neither cargo nor rustc nor maturin can be found (checked);
#   - pip installs the wheel (and numpy from PyPI) with --only-binary :all: (nothing compiled);
#   - a walk runs: 9 s of flat walking at the reference values, which must travel forward and
#     take steady steps, and the package must come from the venv, not the source tree.
# Usage: tools/test-wheel.sh [--append-to LOG] (a cargo-style `test result:` line).
set -euo pipefail
cd "$(dirname "$0")/.."

LOG=""
if [ "${1:-}" = "--append-to" ]; then LOG="$2"; fi
PASS=0
FAIL=0
finish() {
  local status=ok
  [ "$FAIL" = 0 ] && [ "$PASS" -gt 0 ] || { status=FAILED; [ "$FAIL" -gt 0 ] || FAIL=1; }
  echo "test-wheel: $PASS passed, $FAIL failed"
  if [ -n "$LOG" ]; then
    mkdir -p "$(dirname "$LOG")"
    echo "test result: $status. $PASS passed; $FAIL failed; 0 ignored; 0 measured; 0 filtered out; finished in 0s (test-wheel: abi3 wheel without Rust)" >> "$LOG"
  fi
}
trap finish EXIT

shopt -s nullglob
wheels=(target/wheels/cpgwalk-*-abi3-*.whl)
[ "${#wheels[@]}" -ge 1 ] || { echo "test-wheel: no abi3 wheel in target/wheels (make wheel)"; exit 1; }
# The newest, if several versions are there.
wheel=$(ls -t "${wheels[@]}" | head -1)
echo "test-wheel: $wheel"

VENV=target/wheel-test-venv
rm -rf "$VENV"
PY=$(command -v python3)
env -i HOME="$HOME" PATH=/usr/bin:/bin "$PY" -m venv "$VENV"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"; finish' EXIT
# No Rust toolchain in reach: only the venv and the system's /usr/bin:/bin.
run() { (cd "$WORK" && env -i HOME="$HOME" PATH="$PWD/$VENV/bin:/usr/bin:/bin" "$@"); }
VENV="$PWD/$VENV"
if run sh -c 'command -v cargo || command -v rustc || command -v maturin'; then
  echo "test-wheel: a Rust tool is on the reduced PATH"; exit 1
fi
run "$VENV/bin/python" -m pip install -q --disable-pip-version-check --only-binary :all: "$PWD/$wheel"
run "$VENV/bin/python" - <<'EOF'
import os, sys
import cpgwalk

where = os.path.dirname(cpgwalk.__file__)
assert where.startswith(sys.prefix), f"cpgwalk imported from {where}, not from the venv {sys.prefix}"
s = cpgwalk.Scenario.walker(duration=9.0)
r = cpgwalk.run(s)
x = r.column("hip_x")
m = r.metrics
assert x[-1] - x[0] > 3.0, f"the walk travelled {x[-1] - x[0]:.2f} m"
assert m["steady_steps"] >= 5 and not m["stalled"], m
print(f"ok wheel walk: {x[-1] - x[0]:.2f} m in 9 s, {m['steady_steps']} steady steps, step length {m['step_length_m']:.3f} m (cpgwalk from {where})")
EOF
PASS=1
