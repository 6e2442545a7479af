# cpgwalk — the two commands of the README, and a few more.
SHELL := /bin/bash
CARGO ?= cargo
OUT ?= out
CPGWALK := target/release/cpgwalk
SCENARIOS := $(wildcard scenarios/paper/*.toml scenarios/networks/*.toml scenarios/terrain/*.toml)

.PHONY: demo test build bench check-scenarios docs-images clean test-export

## demo: run every paper and network scenario, write figures and metrics to out/
demo: build
	@for s in $(SCENARIOS); do \
	  n=$$(basename $$s .toml); \
	  $(CPGWALK) run $$s --out $(OUT)/$$n --quiet --png || exit $$?; \
	  echo "$$s -> $(OUT)/$$n/"; \
	done
	@echo "figures and metrics are in $(OUT)/: waveforms.svg for networks, strobe.svg/.png for walkers"

build:
	$(CARGO) build --release -p cpgwalk-cli

## test-export: Blender imports every paper walker's BVH and glTF export (FK within 1 cm), the
## Khronos glTF validator reports no errors; one `test result:` line is appended to target/test.log
test-export:
	@mkdir -p target
	@bash tests/export/run.sh --append-to target/test.log

## test: every test of the workspace (doc tests, unit, integration, CLI), then a total
test:
	@mkdir -p target
	@set -o pipefail; ( $(CARGO) test --workspace --doc && $(CARGO) test --workspace --all-targets ) 2>&1 | tee target/test.log
	@$(MAKE) --no-print-directory test-export || true
	@awk '/^test result:/ { p += $$4; f += $$6 } END { printf "tests: %d passed, %d failed\n", p, f; exit (f > 0) }' target/test.log

## bench: criterion benchmarks (ns per PG-step)
bench:
	$(CARGO) bench -p cpgwalk --bench step
	$(CARGO) bench -p cpgwalk --bench walker

## check-scenarios: validate every scenario file
check-scenarios: build
	@for s in $(SCENARIOS); do $(CPGWALK) check $$s > /dev/null || exit $$?; done; echo "all scenarios valid"

## docs-images: regenerate the strobe pictures shown in the README (docs/img/*.svg)
DOC_IMAGES := paper/fig08_flat_arms paper/fig11_slope_c10 paper/fig11_slope_c15 terrain/stairs_up paper/fig13_uneven
docs-images: build
	@mkdir -p docs/img
	@for s in $(DOC_IMAGES); do \
	  n=$$(basename $$s); \
	  $(CPGWALK) run scenarios/$$s.toml --out $(OUT)/docs-$$n --quiet --strobe-interval 0.2 $$( [ $$n = fig08_flat_arms ] && echo --arms ) || exit $$?; \
	  cp $(OUT)/docs-$$n/strobe.svg docs/img/$$n.svg; echo docs/img/$$n.svg; \
	done
	@$(CPGWALK) run scenarios/paper/fig04_disturbance.toml --out $(OUT)/docs-fig04 --quiet && cp $(OUT)/docs-fig04/waveforms.svg docs/img/fig04_disturbance.svg && echo docs/img/fig04_disturbance.svg

clean:
	$(CARGO) clean
	rm -rf $(OUT)
