#!/usr/bin/env bash
# Self-test of tests/check_suites.sh on small made-up logs: it must pass a complete clean run
# and fail each way a run can be incomplete. Run by `make test` before the real verdict.
set -euo pipefail
cd "$(dirname "$0")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

printf '3\tcargo tests/a.rs a\n2\tcargo doc-tests lib\n4\tviewer unit (vitest)\n5\tpython: pytest\n' > "$tmp/expected"
good() {
  cat <<'LOG'
   Doc-tests lib
test result: ok. 2 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.01s
     Running tests/a.rs (target/debug/deps/a-0123456789abcdef)
test result: ok. 3 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.10s
test result: ok. 4 passed; 0 failed; 0 ignored; (viewer unit (vitest))
test result: ok. 5 passed; 0 failed; 0 skipped (python: pytest)
LOG
}
rcs() { printf 'cargo %s\nviewer %s\nexport %s\npython %s\n' "$@"; }

fails=0
expect() { # WANT(0|1) NAME LOG RC [ENV...]
  local want=$1 name=$2 log=$3 rc=$4; shift 4
  local got=0
  env SUITES="cargo viewer export python" "$@" bash ./check_suites.sh "$log" "$rc" "$tmp/expected" > "$tmp/out" 2>&1 || got=1
  if [ "$got" != "$want" ]; then
    echo "check_suites_test: $name: exit $got, expected $want"; cat "$tmp/out"; fails=$((fails + 1))
  fi
}

good > "$tmp/good.log"; rcs 0 0 0 0 > "$tmp/rc0"
expect 0 "a clean run" "$tmp/good.log" "$tmp/rc0"
rcs 0 0 1 0 > "$tmp/rc1"
expect 1 "a suite returned 1 (its lines look fine)" "$tmp/good.log" "$tmp/rc1"
rcs 0 0 0 > "$tmp/rc-missing"
expect 1 "a suite has no return code" "$tmp/good.log" "$tmp/rc-missing"
good | grep -v 'python: pytest' > "$tmp/no-python.log"
expect 1 "a suite wrote no line" "$tmp/no-python.log" "$tmp/rc0"
good | sed 's/ok. 3 passed/ok. 2 passed/' > "$tmp/fewer.log"
expect 1 "a suite ran fewer tests than expected" "$tmp/fewer.log" "$tmp/rc0"
good | sed 's/5 passed; 0 failed; 0 skipped/6 passed; 0 failed; 1 skipped/' > "$tmp/skip.log"
expect 1 "a skipped test" "$tmp/skip.log" "$tmp/rc0"
expect 0 "a skipped test with ALLOW_SKIPS=1" "$tmp/skip.log" "$tmp/rc0" ALLOW_SKIPS=1
good | sed 's/ok. 4 passed; 0 failed/FAILED. 4 passed; 1 failed/' > "$tmp/failed.log"
expect 1 "a failed test" "$tmp/failed.log" "$tmp/rc0"
good | sed 's/3 passed; 0 failed; 0 ignored/3 passed; 0 failed; 1 ignored/' > "$tmp/ignored.log"
expect 1 "an ignored cargo test" "$tmp/ignored.log" "$tmp/rc0"

if [ "$fails" != 0 ]; then
  echo "check_suites_test: $fails case(s) wrong"
  exit 1
fi
echo "check_suites_test: ok (9 cases)"
