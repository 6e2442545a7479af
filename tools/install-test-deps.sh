#!/usr/bin/env bash
# Installs what `make test` needs on a Debian 12 (bookworm) machine that has only Rust (rustup)
# and Node (npm). `make test` runs it first (target test-deps); it is idempotent: anything
# already there is left alone, and apt is only called when a package is missing.
#
#   apt:    blender, python3-numpy  - the export checks (make test-export: Blender's importers)
#           chromium                - the viewer's end-to-end tests (playwright-core drives it)
#           python3-venv            - the Python package's venv (make test-python, make wheel)
#           mono-mcs, mono-runtime  - the C# binding's example (bindings/csharp)
#           gcc                     - the C example (bindings/c/examples); also cargo's linker
#           g++                     - the C example's check that cpgwalk.h compiles as C++
#   rustup: the stable toolchain as default, the wasm32-unknown-unknown target (the viewer)
#   npm:    tests/export (the Khronos glTF validator) and viewer/ packages, exactly as their
#           package-lock.json say (npm ci), when node_modules is missing or older than the lock
# The Python packages (maturin, numpy, pytest, ...) are pip-installed into target/venv by
# make test-python itself.
#
# Needs root (or sudo) only if an apt package is missing. Set CPGWALK_SKIP_APT=1 to skip the
# apt step (then it only reports what is missing).
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(blender python3-numpy chromium python3-venv mono-mcs mono-runtime gcc g++)

say() { echo "test-deps: $*"; }

# --- apt ---
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "${CPGWALK_SKIP_APT:-}" = 1 ]; then
    say "missing apt packages (CPGWALK_SKIP_APT=1, not installed): ${missing[*]}"
  else
    if [ "$(id -u)" = 0 ]; then SUDO=(); elif command -v sudo >/dev/null; then SUDO=(sudo); else
      say "apt packages missing and neither root nor sudo: apt-get install ${missing[*]}"; exit 1
    fi
    say "apt-get install ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    "${SUDO[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq
    "${SUDO[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq "${missing[@]}" >/dev/null
  fi
fi

# --- Rust ---
if ! command -v cargo >/dev/null 2>&1 && [ -x "$HOME/.cargo/bin/cargo" ]; then
  export PATH="$HOME/.cargo/bin:$PATH"
fi
command -v cargo >/dev/null || { say "cargo not found: install Rust (https://rustup.rs)"; exit 1; }
if command -v rustup >/dev/null; then
  rustup show active-toolchain >/dev/null 2>&1 || rustup default stable >/dev/null
  rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
else
  say "rustup not found: make sure the wasm32-unknown-unknown target is installed"
fi

# --- npm ---
command -v npm >/dev/null || { say "npm not found: install Node.js (18 or newer)"; exit 1; }
for d in tests/export viewer; do
  if [ ! -f "$d/node_modules/.package-lock.json" ] || [ "$d/package-lock.json" -nt "$d/node_modules/.package-lock.json" ]; then
    # Up to 3 tries: a registry connection reset mid-install (ECONNRESET, seen in a fresh root)
    # fails `npm ci` as a whole, and a second try usually goes through.
    for try in 1 2 3; do
      say "npm ci in $d${try:+ (try $try of 3)}"
      (cd "$d" && npm ci --no-audit --no-fund --loglevel=error) && break
      [ "$try" = 3 ] && { say "npm ci in $d failed 3 times"; exit 1; }
      sleep 10
    done
  fi
done

say "ok: $(cargo --version), node $(node --version), $(python3 --version 2>&1)$(command -v blender >/dev/null && echo ", $(blender --version 2>/dev/null | head -1)")"
