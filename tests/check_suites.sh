#!/usr/bin/env bash
# `make test`'s verdict: reads the suites' return codes and their `test result:` lines and
# fails unless every suite
#   - returned 0 (a suite killed before it wrote its line, or whose runner failed, counts),
#   - wrote its line and ran at least as many tests as tests/suites.txt expects,
#   - failed no test, and
#   - skipped none (pytest importorskip, vitest skip, cargo #[ignore]): in CI a skip for a
#     missing tool is a failure; ALLOW_SKIPS=1 allows skips (on a machine without a tool).
# Prints the total, one line per problem, and exits 1 on any.
#
# Usage: tests/check_suites.sh LOG RC_FILE EXPECTED
#   LOG       target/test.log: cargo's output and the other suites' `test result:` lines
#   RC_FILE   lines "NAME CODE", one per suite make test ran
#   EXPECTED  lines "MIN<TAB>LABEL" (tests/suites.txt)
# `tests/check_suites.sh --list LOG` prints the counts of LOG in the EXPECTED format.
set -euo pipefail

# Every `test result:` line of LOG as "PASSED FAILED SKIPPED<TAB>LABEL". A cargo line is
# labelled by the `Running` / `Doc-tests` line before it ("cargo tests/walker.rs walker",
# "cargo doc-tests cpgwalk"), any other by its trailing "(label)".
results() {
  awk '
    /^ *Running / {
      bin = $NF; gsub(/[()]/, "", bin); sub(/.*\//, "", bin); sub(/-[0-9a-f]+$/, "", bin)
      src = $2; if (src == "unittests") src = $2 " " $3
      label = "cargo " src " " bin; next
    }
    /^ *Doc-tests / { label = "cargo doc-tests " $2; next }
    /^test result:/ {
      p = f = s = 0
      n = split($0, w, /[ ;.]+/)
      for (i = 2; i <= n; i++) {
        if (w[i] == "passed") p = w[i - 1]
        if (w[i] == "failed") f = w[i - 1]
        if (w[i] == "ignored" || w[i] == "skipped") s += w[i - 1]
      }
      l = label
      if (match($0, / \(.*\)$/)) l = substr($0, RSTART + 2, RLENGTH - 3)
      printf "%d %d %d\t%s\n", p, f, s, l
      label = "cargo (unlabelled)"
    }' "$1"
}

if [ "${1:-}" = "--list" ]; then
  results "$2" | awk -F'\t' '{ split($1, c, " "); n[$2] += c[1] } END { for (l in n) printf "%d\t%s\n", n[l], l }' | sort -t$'\t' -k2
  exit 0
fi

LOG=$1
RC=$2
EXPECTED=$3
problems=()

# Return codes: every suite make test starts (SUITES, default the five of the Makefile) must be
# there, and 0.
for suite in ${SUITES:-cargo viewer export python c}; do
  code=$(awk -v s="$suite" '$1 == s { c = $2 } END { print c }' "$RC" 2>/dev/null || true)
  if [ -z "$code" ]; then
    problems+=("$suite: did not run (no return code)")
  elif [ "$code" != 0 ]; then
    problems+=("$suite: returned $code")
  fi
done

table=$(results "$LOG")
total_p=0 total_f=0 total_s=0
while IFS=$'\t' read -r counts label; do
  [ -n "$counts" ] || continue
  read -r p f s <<< "$counts"
  total_p=$((total_p + p)) total_f=$((total_f + f)) total_s=$((total_s + s))
  [ "$f" = 0 ] || problems+=("$label: $f failed")
  if [ "$s" != 0 ] && [ "${ALLOW_SKIPS:-0}" != 1 ]; then
    problems+=("$label: $s skipped (a skipped test is a failure here; ALLOW_SKIPS=1 allows it)")
  fi
done <<< "$table"

# Minimum counts per suite.
while IFS=$'\t' read -r min label; do
  case "$min" in ''|\#*) continue ;; esac
  got=$(printf '%s\n' "$table" | awk -F'\t' -v l="$label" '$2 == l { split($1, c, " "); n += c[1]; seen = 1 } END { if (seen) print n; else print "none" }')
  if [ "$got" = none ]; then
    problems+=("$label: did not run (expected at least $min tests)")
  elif [ "$got" -lt "$min" ]; then
    problems+=("$label: $got passed, expected at least $min")
  fi
done < "$EXPECTED"

echo "tests: $total_p passed, $total_f failed, $total_s skipped"
if [ ${#problems[@]} -gt 0 ]; then
  printf 'make test FAILED: %s\n' "${problems[@]}"
  exit 1
fi
