#!/usr/bin/env bash
# The C and C# examples of libcpgwalk against `cpgwalk run`, bit for bit (make test-c).
#
# For each scenario: `cpgwalk run` writes trajectory.csv; the C example (linked against
# libcpgwalk.so, and against libcpgwalk.a) and the C# example (mcs, run under mono) each run the
# scenario through the C ABI in 1 and in 2 threads at once and compare every value's bits. A
# trajectory.csv with one value changed in its last digit must make both fail. Installs Debian's
# mono-mcs and mono-runtime if mcs or mono is missing. Prints one `test result:` line, also
# appended to the file after --append-to.
#
#   bash bindings/c/examples/test.sh [--append-to target/test.log]
# Expects target/release/{cpgwalk,libcpgwalk.so,libcpgwalk.a} (make test-c builds them).
set -uo pipefail
cd "$(dirname "$0")/../../.."
log=""
[ "${1:-}" = "--append-to" ] && log="$2"
rel=target/release
out=target/c-test
mkdir -p "$out"
passed=0; failed=0; skipped=0
check() { # check NAME EXPECTED_EXIT CMD...: one test
  local name=$1 want=$2; shift 2
  "$@" > "$out/last.txt" 2>&1; local rc=$?
  if [ "$rc" = "$want" ]; then passed=$((passed + 1)); echo "ok     $name"
  else failed=$((failed + 1)); echo "FAILED $name (exit $rc, wanted $want):"; sed 's/^/    /' "$out/last.txt"; fi
}

if ! command -v mcs > /dev/null || ! command -v mono > /dev/null; then
  echo "installing mono-mcs and mono-runtime (Debian) for the C# example"
  { apt-get update -qq && apt-get install -y -qq mono-mcs mono-runtime; } > "$out/apt.log" 2>&1 || { echo "apt-get failed: see $out/apt.log"; }
fi

CFLAGS=(-std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Werror -O2 -Ibindings/c/include)
check "cc walk.c -lcpgwalk (shared)" 0 cc "${CFLAGS[@]}" bindings/c/examples/walk.c -o "$out/walk" -L$rel -lcpgwalk -Wl,-rpath,"$PWD/$rel" -lpthread
check "cc walk.c libcpgwalk.a (static)" 0 cc "${CFLAGS[@]}" bindings/c/examples/walk.c -o "$out/walk-static" $rel/libcpgwalk.a -lpthread -ldl -lm
if command -v c++ > /dev/null; then
  check "cpgwalk.h compiles as C++ (cpp_compat)" 0 c++ -std=c++11 -Wall -Wextra -Werror -fsyntax-only -x c++ bindings/c/include/cpgwalk.h
else
  skipped=$((skipped + 1)); echo "skip   cpgwalk.h as C++ (no c++ compiler)"
fi
check "mcs Cpgwalk.cs" 0 mcs -nologo -warnaserror -target:library -out:"$out/Cpgwalk.dll" bindings/csharp/Cpgwalk.cs
check "mcs Walk.cs" 0 mcs -nologo -warnaserror -r:"$out/Cpgwalk.dll" -r:System.Numerics -out:"$out/Walk.exe" bindings/csharp/examples/Walk.cs
check "mcs unity/CpgwalkWalker.cs (compiles against a UnityEngine stub; not run)" 0 mcs -nologo -warnaserror -target:library -r:"$out/Cpgwalk.dll" -out:"$out/CpgwalkWalker.dll" bindings/csharp/unity/CpgwalkWalker.cs bindings/csharp/unity/check/UnityEngineStub.cs
cs() { LD_LIBRARY_PATH="$PWD/$rel" mono "$out/Walk.exe" "$@"; }

# A walker with feet (the paper's flat walk with `feet = true`): the pose has the foot bones.
sed 's/^feet = false$/feet = true/' scenarios/paper/fig08_flat_arms.toml > "$out/fig08_feet.toml"
check "fig08_feet.toml has feet = true" 0 grep -qx 'feet = true' "$out/fig08_feet.toml"
for s in scenarios/terrain/mixed_course.toml scenarios/terrain/stairs_down.toml scenarios/paper/fig08_flat_arms.toml "$out/fig08_feet.toml" scenarios/networks/quadruped_walk.toml; do
  n=$(basename "$s" .toml)
  check "cpgwalk run $n" 0 $rel/cpgwalk run "$s" --out "$out/$n" --quiet
  csv="$out/$n/trajectory.csv"
  for t in 1 2; do
    check "C  $n, $t thread(s), shared" 0 "$out/walk" "$s" "$csv" $t
    check "C# $n, $t thread(s)" 0 cs "$s" "$csv" $t
  done
  check "C  $n, 2 threads, static" 0 "$out/walk-static" "$s" "$csv" 2
done

# The comparison can fail: the last digit of one value in the last row changed.
s=scenarios/paper/fig08_flat_arms.toml
awk -F, -v OFS=, 'NR > 1 { last = NR } { line[NR] = $0 } END { for (i = 1; i <= NR; i++) { if (i == last) { split(line[i], f, ","); v = f[2]; d = substr(v, length(v), 1); f[2] = substr(v, 1, length(v) - 1) (d == "1" ? "2" : "1"); s = f[1]; for (j = 2; j in f; j++) s = s "," f[j]; line[i] = s } print line[i] } }' "$out/fig08_flat_arms/trajectory.csv" > "$out/tampered.csv"
check "C  detects one changed value" 1 "$out/walk" "$s" "$out/tampered.csv" 1
check "C# detects one changed value" 1 cs "$s" "$out/tampered.csv" 1

status=ok; [ $failed -eq 0 ] || status=FAILED
line="test result: $status. $passed passed; $failed failed; $skipped skipped (c: libcpgwalk C and C# examples vs cpgwalk run)"
echo "$line"
[ -n "$log" ] && echo "$line" >> "$log"
[ $failed -eq 0 ]
