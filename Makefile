# cpgwalk — the two commands of the README, and a few more.
SHELL := /bin/bash
CARGO ?= cargo
OUT ?= out
CPGWALK := target/release/cpgwalk
SCENARIOS := $(wildcard scenarios/paper/*.toml scenarios/networks/*.toml scenarios/terrain/*.toml)

.PHONY: demo figures test build bench check-scenarios docs-images style-images clean wasm viewer-deps viewer-build test-viewer bench-viewer test-export test-python bench-python test-counts fuzz test-deps wheel test-wheel train-auto eval-auto

## demo: build the CLI, the core as wasm and the viewer, then serve the viewer at http://127.0.0.1:8080/
demo: build viewer-build
	@echo ""
	@echo "cpgwalk viewer: http://127.0.0.1:8080/   (Ctrl-C stops it)"
	@echo ""
	@cd $(VIEWER) && npx vite preview --host 127.0.0.1 --port 8080 --strictPort

## figures: run every paper and network scenario, write figures and metrics to out/
figures: build
	@for s in $(SCENARIOS); do \
	  n=$$(basename $$s .toml); \
	  $(CPGWALK) run $$s --out $(OUT)/$$n --quiet --png || exit $$?; \
	  echo "$$s -> $(OUT)/$$n/"; \
	done
	@echo "figures and metrics are in $(OUT)/: waveforms.svg for networks, strobe.svg/.png for walkers"

build:
	$(CARGO) build --release -p cpgwalk-cli

## wasm: the core for the browser (bindings/wasm), copied to viewer/public/cpgwalk.wasm; built with
## SIMD128 (the crowd's batch lanes as 128-bit vector instructions; every current browser has it)
VIEWER := viewer
WASM_OUT := target/wasm32-unknown-unknown/release/cpgwalk_wasm.wasm
WASM_RUSTFLAGS := -C target-feature=+simd128
wasm:
	@rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
	CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="$(WASM_RUSTFLAGS)" CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_STRIP=true CARGO_PROFILE_RELEASE_LTO=fat CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 $(CARGO) build --release --target wasm32-unknown-unknown -p cpgwalk-wasm
	@mkdir -p $(VIEWER)/public && cp $(WASM_OUT) $(VIEWER)/public/cpgwalk.wasm

## viewer-deps: the viewer's npm packages, exactly as package-lock.json says (npm ci)
viewer-deps: $(VIEWER)/node_modules/.package-lock.json
$(VIEWER)/node_modules/.package-lock.json: $(VIEWER)/package-lock.json
	cd $(VIEWER) && npm ci --no-audit --no-fund

## viewer-build: type-check and bundle the viewer into viewer/dist
viewer-build: wasm viewer-deps
	cd $(VIEWER) && npx tsc --noEmit && npx vite build --logLevel warn

## test-viewer: vitest unit tests, the wasm-vs-native determinism test and the end-to-end tests in
## headless chromium; one `test result:` line per suite is appended to target/test.log
VITEST_SUITES := unit:test/unit determinism:test/determinism e2e:--config=vitest.e2e.config.ts
test-viewer: build viewer-build
	@set -o pipefail; mkdir -p target; fail=0; \
	for s in $(VITEST_SUITES); do \
	  name=$${s%%:*}; args=$${s#*:}; rm -f target/vitest-$$name.json; \
	  ( cd $(VIEWER) && npx vitest run $$args --reporter=default --reporter=json --outputFile.json=../target/vitest-$$name.json ) || fail=1; \
	  node $(VIEWER)/test/summary.mjs target/vitest-$$name.json "viewer $$name (vitest)" | tee -a target/test.log || fail=1; \
	done; exit $$fail

## bench-viewer: frames per second in headless chromium with 1, 100, 1000, 2000 and 5000 walkers, drawing
## time and load (not a test; BENCH_ONLY=5000 runs only those cases)
bench-viewer: viewer-build
	cd $(VIEWER) && npx vitest run --config vitest.bench.config.ts

## test-export: Blender imports every paper walker's BVH and glTF export (FK within 0.25 mm), the
## Khronos glTF validator reports no errors or warnings; one `test result:` line is appended to target/test.log
test-export:
	@mkdir -p target
	@bash tests/export/run.sh --append-to target/test.log

## test-python: the Python package (bindings/python) installed into a venv (target/venv) the way the
## README says (pip install ./bindings/python), then its pytest suite, which compares against the
## CLI; one `test result:` line is appended to target/test.log
PY_VENV := target/venv
PYTHON ?= python3
PY_PIP := $(PY_VENV)/bin/python -m pip --disable-pip-version-check
test-python:
	@mkdir -p target
	@[ -x $(PY_VENV)/bin/python ] || $(PYTHON) -m venv $(PY_VENV)
	@$(PY_PIP) install -q maturin numpy pytest matplotlib mypy pandas dask distributed
	@$(PY_PIP) install -q --force-reinstall --no-deps ./bindings/python
	@$(CARGO) build -q -p cpgwalk-cli
	@rm -f target/pytest.xml; rc=0; \
	CPGWALK_CLI=$(CURDIR)/target/debug/cpgwalk MPLBACKEND=Agg $(PY_VENV)/bin/python -m pytest bindings/python/tests -q -p no:cacheprovider --junitxml=target/pytest.xml || rc=$$?; \
	$(PY_VENV)/bin/python -c 'import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); s = r if r.tag == "testsuite" else r[0]; t, f, e, k = (int(s.get(a, 0)) for a in ("tests", "failures", "errors", "skipped")); print("test result: %s. %d passed; %d failed; %d skipped (python: pytest)" % ("ok" if f + e == 0 else "FAILED", t - f - e - k, f + e, k))' target/pytest.xml | tee -a target/test.log; \
	exit $$rc

## bench-python: batch speed-up of the Python package, 200 ten-second walker runs on 1 vs 2 threads, then
## 1000 ten-second walkers through the SIMD batch against each run alone (CPGWALK_SIMD=off) (not a test)
bench-python:
	@[ -x $(PY_VENV)/bin/python ] || $(MAKE) --no-print-directory test-python
	$(PY_VENV)/bin/python bindings/python/benchmarks/batch_speedup.py
	$(PY_VENV)/bin/python bindings/python/benchmarks/batch_lanes.py

## test-deps: install what the tests need on a fresh Debian machine with Rust and Node (apt
## packages, the wasm target, npm packages; tools/install-test-deps.sh says which); `make test`
## runs it first
test-deps:
	@bash tools/install-test-deps.sh

## wheel: the Python package as an abi3 wheel (CPython >= 3.9, any version) in target/wheels/,
## built by maturin (pip-installed into target/wheel-venv)
WHEEL_VENV := target/wheel-venv
wheel:
	@[ -x $(WHEEL_VENV)/bin/python ] || $(PYTHON) -m venv $(WHEEL_VENV)
	@$(WHEEL_VENV)/bin/python -m pip install -q --disable-pip-version-check 'maturin>=1.9,<2'
	cd bindings/python && ../../$(WHEEL_VENV)/bin/maturin build --release --out ../../target/wheels

## test-wheel: install the wheel into a fresh venv with no Rust toolchain on PATH and run a walk
## (tools/test-wheel.sh); one `test result:` line is appended to target/test.log
test-wheel: wheel
	@bash tools/test-wheel.sh --append-to target/test.log

## test-c: libcpgwalk (bindings/c) as target/release/libcpgwalk.so and .a; its C example (cc, shared
## and static) and the C# example (Debian's mono-mcs, installed if missing; run under mono) equal
## `cpgwalk run`'s trajectory.csv bit for bit, in 1 and 2 threads at once; one `test result:` line
## is appended to target/test.log
.PHONY: test-c
test-c:
	@mkdir -p target
	$(CARGO) build --release -p libcpgwalk -p cpgwalk-cli
	@bash bindings/c/examples/test.sh --append-to target/test.log

ALLOW_SKIPS ?= 0
## test: every suite (cargo's doc, unit, integration and CLI tests, the viewer's, the export
## checks, the Python package's, the C and C# examples), each run even when another fails, then a total. Fails if any
## suite returned nonzero, failed a test, skipped one (ALLOW_SKIPS=1 allows skips), or ran fewer
## tests than tests/suites.txt expects (tests/check_suites.sh; `make test-counts` prints the counts)
test: test-deps
	@mkdir -p target; rm -f target/test.log target/test-rc.log
	@set -o pipefail; ( $(CARGO) test --workspace --doc && $(CARGO) test --workspace --all-targets --no-fail-fast ) 2>&1 | tee target/test.log; echo "cargo $$?" >> target/test-rc.log
	@$(MAKE) --no-print-directory test-viewer; echo "viewer $$?" >> target/test-rc.log
	@$(MAKE) --no-print-directory test-export; echo "export $$?" >> target/test-rc.log
	@$(MAKE) --no-print-directory test-python; echo "python $$?" >> target/test-rc.log
	@$(MAKE) --no-print-directory test-c; echo "c $$?" >> target/test-rc.log
	@$(MAKE) --no-print-directory test-wheel; echo "wheel $$?" >> target/test-rc.log
	@bash tests/check_suites_test.sh && ALLOW_SKIPS=$(ALLOW_SKIPS) bash tests/check_suites.sh target/test.log target/test-rc.log tests/suites.txt

## test-counts: the tests each suite ran in the last `make test` (target/test.log), in the format
## of tests/suites.txt
test-counts:
	@bash tests/check_suites.sh --list target/test.log

## test-nosimd: the core's tests with the SIMD lanes off (CPGWALK_SIMD=off: the batch steps each walker
## alone, the single walker's network takes the scalar RK4; the
## lane-equality tests still ask for the lanes explicitly)
.PHONY: test-nosimd
test-nosimd:
	CPGWALK_SIMD=off $(CARGO) test -p cpgwalk

## bench: criterion benchmarks (ns per PG-step)
bench:
	$(CARGO) bench -p cpgwalk --bench step
	$(CARGO) bench -p cpgwalk --bench walker

## train-auto: train the auto controller's constants on random courses with the tuner and
## write crates/cpgwalk/data/auto_learned.toml (the learned preset, with its provenance);
## reproducible from TRAIN_SEED (same seed, same walker -> same file but for commit and date).
## Goals finish + pose (the human-pose bounds). About 4 min on an idle 2-core machine with the defaults (about 7 min CPU: 98 runs x (80 random + 40 style
## courses); the budget is <= 30 min); not part of make test
TRAIN_SEED ?= 1
TRAIN_BUDGET ?= 98
TRAIN_COURSES ?= 80
TRAIN_SIGMA ?= 0.1
train-auto:
	$(CARGO) build --release -q -p cpgwalk-tune --bin train_auto
	target/release/train_auto --seed $(TRAIN_SEED) --budget $(TRAIN_BUDGET) --courses $(TRAIN_COURSES) --sigma $(TRAIN_SIGMA) \
	  --out crates/cpgwalk/data/auto_learned.toml --git-commit $$(git rev-parse --short HEAD) --date $$(date -u +%F)

## eval-auto: the learned and the hand-rules auto on 200 held-out random courses (a table)
eval-auto:
	$(CARGO) build --release -q -p cpgwalk-tune --bin eval_auto
	target/release/eval_auto --count 200

## check-scenarios: validate every scenario file
check-scenarios: build
	@for s in $(SCENARIOS); do $(CPGWALK) check $$s > /dev/null || exit $$?; done; echo "all scenarios valid"

## docs-images: regenerate the strobe pictures shown in the README (docs/img/*.svg)
DOC_IMAGES := paper/fig08_flat_arms paper/fig11_slope_c10 paper/fig11_slope_c15 terrain/stairs_up paper/fig12_stairs terrain/stairs_down paper/fig13_uneven
docs-images: build
	@mkdir -p docs/img
	@for s in $(DOC_IMAGES); do \
	  n=$$(basename $$s); \
	  $(CPGWALK) run scenarios/$$s.toml --out $(OUT)/docs-$$n --quiet --strobe-interval 0.2 $$( [ $$n = fig08_flat_arms ] && echo --arms ) || exit $$?; \
	  cp $(OUT)/docs-$$n/strobe.svg docs/img/$$n.svg; echo docs/img/$$n.svg; \
	done
	@$(CPGWALK) run scenarios/paper/fig04_disturbance.toml --out $(OUT)/docs-fig04 --quiet && cp $(OUT)/docs-fig04/waveforms.svg docs/img/fig04_disturbance.svg && echo docs/img/fig04_disturbance.svg

## style-images: the ten style presets side by side (docs/img/styles.png, shown in the README)
style-images: build
	@python3 tools/style_strobes.py $(CPGWALK) docs/img/styles.png

clean:
	$(CARGO) clean
	rm -rf $(OUT)

## fuzz: the three fuzz targets of fuzz/ (parser+compile, a short run, the live API) with libFuzzer
## on nightly Rust, FUZZ_SECONDS each (default 300), seeded from scenarios/; crashes go to
## fuzz/artifacts/. Not part of `make test` or CI. Results: docs/reliability.md
FUZZ_SECONDS ?= 300
FUZZ_TARGETS ?= parse_compile short_run live
FUZZ_TRIPLE := $(shell rustc -vV 2>/dev/null | sed -n 's/^host: //p')
# What cargo-fuzz sets (coverage counters and comparison tracing), without a sanitizer: the
# code under test has no unsafe. The --target keeps the flags off build scripts and macros.
FUZZ_RUSTFLAGS := -Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table -Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing -Cdebug-assertions -Coverflow-checks
fuzz:
	@rustup toolchain list | grep -q '^nightly' || { echo "make fuzz needs nightly Rust (rustup toolchain install nightly)"; exit 2; }
	cd fuzz && RUSTFLAGS="$(FUZZ_RUSTFLAGS)" $(CARGO) +nightly build --release --target $(FUZZ_TRIPLE) --bins
	@set -o pipefail; for t in $(FUZZ_TARGETS); do \
	  mkdir -p fuzz/corpus/$$t fuzz/artifacts/$$t; cp scenarios/*/*.toml fuzz/corpus/$$t/; \
	  echo "fuzz $$t for $(FUZZ_SECONDS) s"; \
	  fuzz/target/$(FUZZ_TRIPLE)/release/$$t fuzz/corpus/$$t -dict=fuzz/toml.dict -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
	    -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -artifact_prefix=fuzz/artifacts/$$t/ > fuzz/artifacts/$$t.log 2>&1 \
	    || { tail -40 fuzz/artifacts/$$t.log; echo "fuzz $$t: CRASH (input in fuzz/artifacts/$$t/)"; exit 1; }; \
	  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|DONE" fuzz/artifacts/$$t.log; \
	done
